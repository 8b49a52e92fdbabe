# What a newcomer runs first (issue 23): the scripts' --help and the demo's exit status.

# scripts/test.sh --help (and -h, anywhere among the ctest arguments) prints what it does
# and builds nothing: the build folder it would use must not appear.
add_test(NAME functional_test_sh_help
  COMMAND sh -c "set -e; b=\"$2/functional_test_sh_help.build\"; rm -rf \"$b\"; \
    SWARM_BUILD=\"$b\" bash \"$1/scripts/test.sh\" --help > \"$b.out\"; \
    grep -q 'CTEST_ARGS' \"$b.out\"; grep -q -- '--help' \"$b.out\"; \
    SWARM_BUILD=\"$b\" bash \"$1/scripts/test.sh\" -R nothing -h > \"$b.out\"; grep -q 'CTEST_ARGS' \"$b.out\"; \
    test ! -e \"$b\"; bash \"$1/scripts/demo.sh\" --help | grep -q -- '--no-build'; \
    rc=0; bash \"$1/scripts/demo.sh\" --bogus 2> /dev/null || rc=$?; test $rc -eq 2; \
    rm -f \"$b.out\"; echo PASS"
  sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(functional_test_sh_help PROPERTIES TIMEOUT 30 PASS_REGULAR_EXPRESSION "PASS")

# scripts/demo.sh exits with the mission's outcome: 1 and "mission FAILED" when it failed
# (roundup, seed 1: its goal is met in no episode of `swarm-trainer eval --episodes 1
# --seed 1`), 0 when it succeeded (navigate, seed 1). Lockstep, so the outcome is that of
# eval; the programs already built (--no-build), a domain from SWARM_TEST_DOMAIN_BASE and
# the PID, results in the build folder.
add_test(NAME functional_demo_outcome
  COMMAND sh -c "set -e; o=\"$2/functional_demo_outcome\"; rm -rf \"$o\"; \
    d=$(( (\${SWARM_TEST_DOMAIN_BASE:-0} + ($$ % 19) * 12 + 9) % 233 )); \
    set -- \"$1/scripts/demo.sh\" --no-build --mode lockstep --seed 1 --domain $d; \
    rc=0; bash \"$@\" --mission roundup --out \"$o/roundup\" > /dev/null 2> \"$o.err\" || rc=$?; \
    test $rc -eq 1; grep -q 'mission FAILED (outcome=failed, seed 1)' \"$o.err\"; \
    bash \"$@\" --mission navigate --out \"$o/navigate\" > /dev/null 2> \"$o.err\"; \
    grep -q 'mission succeeded' \"$o.err\"; rm -rf \"$o\" \"$o.err\"; echo PASS"
  sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(functional_demo_outcome PROPERTIES TIMEOUT 120 LABELS dds
  ENVIRONMENT "SWARM_BUILD=${CMAKE_BINARY_DIR}" PASS_REGULAR_EXPRESSION "PASS")

# Every program's --help shows the defaults of its options (CLI11 capture_default_str), and
# a mistyped long option is a usage error (2) that names the closest one (issue 23).
if(TARGET swarm_bench AND TARGET swarm-report)
  add_test(NAME functional_help_defaults_and_typos
    COMMAND sh -c "set -e; b=\"$1\"; o=\"$2/functional_help\"; \
      \"$b/swarm-trainer\" eval --help > \"$o\"; grep -q -- '--episodes .*=100$' \"$o\"; \
      grep -q -- '--policy .*=actor$' \"$o\"; \
      \"$b/swarm-trainer\" bench --help | grep -q -- '--rounds .*=40$'; \
      \"$b/swarm-groundstation\" --help | grep -q -- '--discovery .*=simple$'; \
      \"$b/swarm-onboard\" --help | grep -q -- '--domain .*=0$'; \
      \"$b/swarm-ctl\" --help | grep -q -- '--timeout .*=5$'; \
      \"$b/swarm-bench\" --help | grep -q -- '--count INT=2000 '; \
      \"$b/swarm-sim\" bench --help | grep -q -- '--seconds .*=1$'; \
      \"$b/swarm-model\" random --help | grep -q -- '--seed UINT=1 '; \
      \"$b/swarm-report\" --help | grep -q -- '--seeds TEXT=1 2 3 '; \
      rc=0; \"$b/swarm-trainer\" eval --episods 5 2> \"$o\" || rc=$?; test $rc -eq 2; \
      grep -q 'swarm-trainer: unknown option --episods; did you mean --episodes?' \"$o\"; \
      rc=0; \"$b/swarm-groundstation\" --mision x.yaml 2> \"$o\" || rc=$?; test $rc -eq 2; \
      grep -q 'did you mean --mission?' \"$o\"; \
      rc=0; \"$b/swarm-ctl\" --domian 3 status 2> \"$o\" || rc=$?; test $rc -eq 2; \
      grep -q 'did you mean --domain?' \"$o\"; \
      rc=0; \"$b/swarm-sim\" rollout --mission x --zzzzzz 2> \"$o\" || rc=$?; test $rc -eq 2; \
      if grep -q 'did you mean' \"$o\"; then exit 1; fi; \
      rm -f \"$o\"; echo PASS"
    sh $<TARGET_FILE_DIR:swarm-trainer> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(functional_help_defaults_and_typos PROPERTIES TIMEOUT 30
    PASS_REGULAR_EXPRESSION "PASS")
endif()

# swarm-bench says on stderr what it measures as each section starts (it was silent for
# 20 s); stdout keeps only the key=value figures. Short counts; domains D..D+4 of its own.
# The round-trip count is any (a loaded machine loses a sample of the 50 now and then: 49
# in one of two runs beside a loopback suite).
if(TARGET swarm_bench)
  add_test(NAME functional_bench_progress
    COMMAND sh -c "set -e; o=\"$2/functional_bench_progress\"; \
      d=$(( (\${SWARM_TEST_DOMAIN_BASE:-0} + 150 + ($$ % 10) * 5) % 224 )); \
      \"$1\" --count 50 --steps 20 --domain $d > \"$o.out\" 2> \"$o.err\"; \
      n=$(sed -n 's|^swarm-bench: \\[1/\\([0-9]*\\)\\] DDS round trip, 50 samples .*|\\1|p' \"$o.err\"); \
      test -n \"$n\"; test $(grep -c '^swarm-bench: \\[[0-9]*/'$n'\\] ' \"$o.err\") -eq $n; \
      grep -q \"^swarm-bench: \\[$n/$n\\] realtime mission, 10 UAVs at 100 Hz, 20 steps\" \"$o.err\"; \
      grep -q '^raw_rtt_samples=[1-9]' \"$o.out\"; grep -q '^realtime10_100hz_steps=20$' \"$o.out\"; \
      if grep -v '=' \"$o.out\"; then exit 1; fi; rm -f \"$o.out\" \"$o.err\"; echo PASS"
    sh $<TARGET_FILE:swarm_bench> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(functional_bench_progress PROPERTIES TIMEOUT 120 LABELS dds
    ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/swarm_profiles.xml"
    PASS_REGULAR_EXPRESSION "PASS")
endif()

# swarm-groundstation --steps N flies N steps whatever run.steps says (issue 23: missions had
# no --steps), in lockstep with the shipped models (7 steps do not reach the goal: exit 1,
# the mission's verdict); its own domain and topic prefix.
if(TARGET swarm_groundstation AND TARGET swarm_onboard)
  add_test(NAME functional_groundstation_steps
    COMMAND sh -c "set -e; o=\"$3/functional_gs_steps_$$\"; rm -rf \"$o\"; \
      d=$(( (\${SWARM_TEST_DOMAIN_BASE:-0} + 201 + ($$ % 10)) % 232 )); \
      rc=0; \"$1\" --mission \"$2/config/missions/navigate.yaml\" --launch-onboard --models \"$2/models/navigate\" \
        --steps 7 --domain $d --topic-prefix gs_steps_$$ --out \"$o\" > \"$o.out\" 2> \"$o.err\" || rc=$?; \
      test $rc -le 1; grep -q '^steps=7$' \"$o.out\"; test $(wc -l < \"$o/trajectory.csv\") -eq $((1 + 8 * 3)); \
      rc=0; \"$1\" --mission \"$2/config/missions/navigate.yaml\" --steps -1 2> \"$o.err\" || rc=$?; test $rc -ne 0; \
      rm -rf \"$o\" \"$o.out\" \"$o.err\"; echo PASS"
    sh $<TARGET_FILE:swarm_groundstation> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(functional_groundstation_steps PROPERTIES TIMEOUT 120 LABELS dds
    ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/swarm_profiles.xml"
    PASS_REGULAR_EXPRESSION "PASS")
endif()
