# swarm-report: docs/results.md and its plots from the runs of scripts/reproduce.sh.
find_package(ZLIB REQUIRED)  # the committed runs' train.csv.gz
add_executable(swarm-report swarm_report.cpp runs.cpp report.cpp sections.cpp)
target_link_libraries(swarm-report PRIVATE swarm::plot swarm::trainer swarm::warnings swarm::cli
  nlohmann_json::nlohmann_json ZLIB::ZLIB)

# An expected run that is absent is an error naming it, never a row of zeros.
add_test(NAME report_missing_run_is_an_error
  COMMAND swarm-report --runs ${PROJECT_SOURCE_DIR}/tests/data --out ${CMAKE_CURRENT_BINARY_DIR}/report-test
          --variants navigate_maddpg --seeds 7)
set_tests_properties(report_missing_run_is_an_error PROPERTIES
  PASS_REGULAR_EXPRESSION "navigate_maddpg_s7: missing run")

# swarm-report's notes on a runs folder that lacks figures the notes quote (the committed
# runs read with seed 1 only, as `scripts/reproduce.sh --seeds 1` has them): an error naming the
# file, line and figure in a full report; printed as missing, and listed, in a trial
# (--trial). The full set of seeds still passes strictly.
add_test(NAME functional_report_trial
  COMMAND sh -c "set -e; r=\"$1\"; s=\"$2\"; o=\"$3/functional_report_trial\"; rm -rf \"$o\"; \
    cd \"$s\"; set -- --runs docs/results/runs --experiment-configs config/train/experiments \
      --experiments docs/results/experiments --scaling docs/results/scaling --notes docs/results-notes.md; \
    rc=0; \"$r\" \"$@\" --out \"$o/strict\" --seeds 1 2> \"$o.err\" || rc=$?; test $rc -eq 1; \
    grep -q 'docs/results-notes.md:[0-9]*: unknown figure {{navigate.alloc.s2.R}}' \"$o.err\"; \
    \"$r\" \"$@\" --out \"$o/trial\" --seeds 1 --trial 2> \"$o.err\"; \
    grep -q 'trial: [1-9][0-9]* figures the notes quote are missing' \"$o.err\"; \
    grep -q 'not in this report and print as missing' \"$o/trial/results.md\"; \
    grep -q 'docs/results-notes.md:[0-9]*: {{navigate.alloc.s2.R}}' \"$o/trial/results.md\"; \
    if grep -v '^- ' \"$o/trial/results.md\" | grep -q '{{'; then exit 1; fi; \
    \"$r\" \"$@\" --out \"$o/full\" > /dev/null; \
    if grep -q 'print as missing' \"$o/full/results.md\"; then exit 1; fi; \
    rm -rf \"$o\" \"$o.err\"; echo PASS"
  sh $<TARGET_FILE:swarm-report> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(functional_report_trial PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "PASS")
