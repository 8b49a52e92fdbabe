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
