#!/usr/bin/env bash
# The checking builds (docs/checks.md), after scripts/test.sh in CI:
#   asan  AddressSanitizer + UBSan build (clang, -O1, stops at the first report) of every
#         test's programs, with the libFuzzer targets; ctest of the unit, conformance,
#         functional and loopback DDS tests and the replay of every committed fuzz input;
#   fuzz  each libFuzzer target for SWARM_FUZZ_SECONDS (default 20) from its corpus;
#   tsan  ThreadSanitizer build (clang, -O1) of the programs with threads of their own
#         (processes, loopback helpers, onboard and ground-station unit tests); ctest of
#         the loopback tests, those unit tests and the proof that a race is still seen.
# Prints the wall-clock and CPU time of every stage. Non-zero on any failure, any
# sanitizer report (of any process a test started) or fuzz crash.
# Usage: scripts/check.sh [asan] [fuzz] [tsan]   (default: all three, in this order)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then
  sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 0
fi
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(asan fuzz tsan)
for s in "${stages[@]}"; do
  case "$s" in
    asan|fuzz|tsan) ;;
    *) swarm_log "error: unknown stage '$s' (asan, fuzz, tsan)"; exit 2 ;;
  esac
done

ASAN_BUILD="${SWARM_ASAN_BUILD:-$SWARM_ROOT/build-asan}"
TSAN_BUILD="${SWARM_TSAN_BUILD:-$SWARM_ROOT/build-tsan}"
FUZZ_SECONDS="${SWARM_FUZZ_SECONDS:-20}"
FUZZ_TARGETS=(model mission train_config dds)
JOBS="$(nproc)"
CXX_CLANG="${SWARM_CLANG:-clang++-14}"

# What each stage builds and tests (docs/checks.md). asan: the default target with
# SWARM_TOOLS=OFF, i.e. every program a test runs (not swarm-bench, swarm-report), and
# every test that build defines (all but the network-namespace ones). tsan: only the
# programs with threads of their own that its tests run; its ctest selects exactly the
# tests of those programs by name, so no test of an unbuilt program runs.
# The programs: the target swarm_tsan_programs (tests/sanitizers/CMakeLists.txt); the tests:
# loopback_* (tests/dds/loopback_test.py), unit_* (only onboard_gs_tests in this build),
# tsan_race_* (tests/sanitizers). A test of a program left out would fail as not built.
TSAN_TESTS='^(loopback_|unit_|tsan_race_)'

# Sanitizer options for every process the tests start (the loopback tests' children
# inherit them). A report ends the process with a non-zero status, which fails the test.
# new_delete_type_mismatch=0: Debian's libfastrtps.so.2.9 deletes its StatisticsReaderImpl
# (64 bytes) through a base of 56 bytes when any participant is destroyed, so every DDS
# process would stop there at exit (ASan cannot suppress this report by library).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:new_delete_type_mismatch=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="suppressions=$SWARM_ROOT/tests/sanitizers/tsan.supp:halt_on_error=0:exitcode=66:second_deadlock_stack=1:report_signal_unsafe=0"
export LSAN_OPTIONS="suppressions=$SWARM_ROOT/tests/sanitizers/lsan.supp:print_suppressions=0"

# Stage times: wall clock, and the CPU time (user + system) of everything the stage ran,
# which does not depend on what else the machine is doing: on an idle machine a build
# stage takes about its CPU time divided by the cores.
times=()
stage_start=0
stage_cpu=0
cpu_file="$(mktemp)"
# Sets `cpu` to the CPU seconds of this shell's finished children so far. `times` must run
# in this shell, not in a $(...) subshell (a subshell starts with its children's times at 0).
cpu=0
cpu_now() {
  times >"$cpu_file"
  cpu=$(awk 'NR == 2 { split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%d", u[1] * 60 + u[2] + s[1] * 60 + s[2] }' "$cpu_file")
}
begin() { stage_start=$SECONDS; cpu_now; stage_cpu=$cpu; swarm_log "== $1"; }
finish() {
  cpu_now
  local t=$((SECONDS - stage_start)) c=$((cpu - stage_cpu))
  times+=("$(printf '%-30s %5d s wall %6d s CPU' "$1" "$t" "$c")")
  swarm_log "== $1: $t s wall, $c s CPU"
}
print_times() {
  swarm_log "stage times ($JOBS cores; load average now: $(cut -d' ' -f1-3 /proc/loadavg)):"
  local line
  for line in "${times[@]}"; do swarm_log "  $line"; done
  rm -f "$cpu_file"
}
trap print_times EXIT

configure() {  # dir, then cmake options
  local dir="$1"
  shift
  mkdir -p "$dir"
  cmake -S "$SWARM_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DSWARM_TOOLS=OFF \
    -DCMAKE_CXX_COMPILER="$CXX_CLANG" "$@" >"$dir/configure.log" 2>&1 ||
    { cat "$dir/configure.log" >&2; swarm_log "error: configure of $dir failed"; return 1; }
}

# ctest in a sanitizer build. Every sanitizer report of every process the tests start also
# goes to a file in DIR/sanitizer-reports/ (log_path): a test that stops its children
# itself may not look at their exit status, so any file there fails the stage too.
run_ctest() {  # dir, then ctest options
  local dir="$1"
  shift
  local reports="$dir/sanitizer-reports"
  rm -rf "$reports"
  mkdir -p "$reports"
  local status=0
  (cd "$dir" &&
    ASAN_OPTIONS="$ASAN_OPTIONS:log_path=$reports/asan" \
    UBSAN_OPTIONS="$UBSAN_OPTIONS:log_path=$reports/ubsan" \
    TSAN_OPTIONS="$TSAN_OPTIONS:log_path=$reports/tsan" \
    ctest --output-on-failure --no-tests=error -j"$JOBS" --timeout 300 "$@") || status=$?
  [ "$status" = 0 ] || swarm_ctest_digest "$dir"
  local f n=0
  for f in "$reports"/*; do
    [ -e "$f" ] || continue
    n=$((n + 1))
    swarm_log "sanitizer report $f:"
    head -n 60 "$f" >&2
  done
  if [ $n -gt 0 ]; then
    swarm_log "error: $n sanitizer report file(s) in $reports"
    status=1
  fi
  return $status
}

swarm_install_deps
command -v "$CXX_CLANG" >/dev/null || { swarm_log "error: $CXX_CLANG not found (scripts/common.sh installs clang-14)"; exit 1; }

for stage in "${stages[@]}"; do
  case "$stage" in
    asan)
      begin "asan build"
      configure "$ASAN_BUILD" -DSWARM_SANITIZE=address -DSWARM_FUZZ=ON
      cmake --build "$ASAN_BUILD" -j"$JOBS"
      finish "asan+ubsan build"
      begin "asan tests"
      # All but the one test of learning (TrainerTrainingRun: a short real training run,
      # about 14 s in the Release build of scripts/test.sh and over its 120 s timeout in
      # this Debug -O1 build); the trainer's code is still run here by the other trainer
      # tests (learner, replay, CLI train-then-eval). Nor the DDS Security tests that fly
      # encrypted traffic: once in a clean-clone run, swarm-onboard died of a SEGV inside
      # Debian's Fast DDS 2.9 crypto plugin, in its receive thread
      # (AESGCMGMAC_Transform::lookup_reader from SecurityManager::decode_rtps_submessage),
      # no frame of ours on the stack; they run in scripts/test.sh, and secure_keys (our
      # swarm-keys) still runs here.
      run_ctest "$ASAN_BUILD" -E '^unit_TrainerTrainingRun[.]|^secure_(Secure[.]|lockstep|deploy_|idle_stop)'
      finish "asan+ubsan tests"
      ;;
    fuzz)
      [ -x "$ASAN_BUILD/bin/fuzz_model" ] || { swarm_log "error: run the asan stage first"; exit 1; }
      begin "fuzz"
      # $JOBS targets at a time, each for $FUZZ_SECONDS. New inputs go to the build folder's
      # corpus; the committed one is only read. A crash, leak, timeout (10 s per input) or
      # more than 2 GiB stops a target with a non-zero status and leaves the input in
      # $ASAN_BUILD/fuzz/<target>/artifacts/.
      pids=()
      for t in "${FUZZ_TARGETS[@]}"; do
        work="$ASAN_BUILD/fuzz/$t"
        mkdir -p "$work/corpus" "$work/artifacts"
        dict=()
        [ -f "$SWARM_ROOT/tests/fuzz/$t.dict" ] && dict=(-dict="$SWARM_ROOT/tests/fuzz/$t.dict")
        "$ASAN_BUILD/bin/fuzz_$t" "${dict[@]}" -max_total_time="$FUZZ_SECONDS" -timeout=10 \
          -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
          -artifact_prefix="$work/artifacts/" "$work/corpus" \
          "$SWARM_ROOT/tests/fuzz/corpus/$t" >"$work/fuzz.log" 2>&1 &
        pids+=($!)
        if [ ${#pids[@]} -ge "$JOBS" ]; then wait "${pids[0]}" || true; pids=("${pids[@]:1}"); fi
      done
      wait || true
      failed=0
      for t in "${FUZZ_TARGETS[@]}"; do
        log="$ASAN_BUILD/fuzz/$t/fuzz.log"
        runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
        if [ -z "$runs" ] || [ -n "$(ls -A "$ASAN_BUILD/fuzz/$t/artifacts")" ]; then
          tail -n 60 "$log" >&2
          swarm_log "error: fuzz_$t found a failure; the input is in $ASAN_BUILD/fuzz/$t/artifacts/"
          failed=1
        else
          swarm_log "fuzz_$t: $runs runs in $FUZZ_SECONDS s, $(grep -o 'cov: [0-9]*' "$log" | tail -n 1), no failure"
        fi
      done
      finish "fuzz (${#FUZZ_TARGETS[@]} targets x $FUZZ_SECONDS s)"
      if [ $failed -ne 0 ]; then
        swarm_log "make each a regression test: copy the input into tests/fuzz/corpus/<target>/ and fix the reader"
        exit 1
      fi
      ;;
    tsan)
      begin "tsan build"
      configure "$TSAN_BUILD" -DSWARM_SANITIZE=thread
      cmake --build "$TSAN_BUILD" -j"$JOBS" --target swarm_tsan_programs
      finish "tsan build"
      begin "tsan tests"
      run_ctest "$TSAN_BUILD" -R "$TSAN_TESTS"
      finish "tsan tests"
      ;;
  esac
done
swarm_log "all checks passed"
