#!/bin/sh
# Runs tsan_race (tsan_race.cpp) in the ThreadSanitizer build with the project's
# suppressions and checks what TSan says:
#   race   exit 66 (TSan's) and a data-race report whose stack names our listener
#          (RaceListener::on_data_available): tsan.supp does not hide our own races;
#   inversion  exit 66 and a lock-order-inversion report naming the listener;
#   clean  exit 0 and no ThreadSanitizer report from either process.
# Usage: tsan_race_test.sh TSAN_RACE_BINARY SUPPRESSIONS_FILE race|inversion|clean
set -u
bin="$1" supp="$2" mode="$3"
domain=$(( (${SWARM_TEST_DOMAIN_BASE:-0} + ($$ % 19) * 12 + 10) % 233 ))
out="$(mktemp)"
# Reports to stderr here (not to check.sh's log_path), so this script can read them. The
# log_path of UBSAN_OPTIONS applies to the TSan runtime too (check.sh sets one): cleared.
UBSAN_OPTIONS="print_stacktrace=1" ASAN_OPTIONS="" \
TSAN_OPTIONS="suppressions=$supp:halt_on_error=0:exitcode=66:report_signal_unsafe=0" \
  "$bin" --mode "$mode" --domain "$domain" --topic-prefix "tsan_race_$$" --timeout 60 \
  >"$out" 2>&1
status=$?
cat "$out"
fail() { echo "FAIL tsan_race $mode: $*"; rm -f "$out"; exit 1; }
reports=$(grep -c "WARNING: ThreadSanitizer" "$out")
case "$mode" in
  race)
    [ "$status" -eq 66 ] || fail "exit status $status, not 66 (TSan's)"
    grep -q "WARNING: ThreadSanitizer: data race" "$out" || fail "no data-race report"
    grep -q "RaceListener::on_data_available" "$out" ||
      fail "the data-race report does not name the listener"
    grep -q "tsan_race: listener thread stored mission" "$out" ||
      fail "the program did not confirm the listener ran on a Fast DDS thread"
    ;;
  inversion)
    [ "$status" -eq 66 ] || fail "exit status $status, not 66 (TSan's)"
    grep -q "WARNING: ThreadSanitizer: lock-order-inversion" "$out" ||
      fail "no lock-order-inversion report"
    grep -q "RaceListener::on_data_available" "$out" ||
      fail "the lock-order-inversion report does not name the listener"
    grep -q "tsan_race: listener thread stored mission" "$out" ||
      fail "the program did not confirm the listener ran on a Fast DDS thread"
    ;;
  clean)
    [ "$status" -eq 0 ] || fail "exit status $status, not 0"
    [ "$reports" -eq 0 ] || fail "$reports ThreadSanitizer reports"
    ;;
  *) fail "mode must be race, inversion or clean" ;;
esac
rm -f "$out"
echo "PASS tsan_race $mode ($reports ThreadSanitizer reports)"
