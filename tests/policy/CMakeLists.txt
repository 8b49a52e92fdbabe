# Unit tests of the pure libraries owned here: the actor and its model file.
# ../support/alloc_counter.cpp counts every allocation (the C allocation functions, every
# operator new, Eigen); ../support/test_alloc_counter.cpp proves it sees each path.
add_executable(policy_tests
  test_model_file.cpp
  test_model_examples.cpp
  test_shipped_examples.cpp
  test_actor_runner.cpp
  test_model_set.cpp
  test_shared_model.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/alloc_counter.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_alloc_counter.cpp)
target_include_directories(policy_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(policy_tests PRIVATE swarm::policy swarm::warnings GTest::gtest_main)
target_compile_definitions(policy_tests PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(policy_tests TEST_PREFIX "unit_")

# The scripted oracle. oracle.cpp belongs to the trainer library too; it is compiled in
# here so these tests need nothing of the trainer but that one file.
add_executable(oracle_tests
  test_oracle.cpp
  ${PROJECT_SOURCE_DIR}/trainer/src/oracle.cpp)
target_include_directories(oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/trainer/include)
target_link_libraries(oracle_tests PRIVATE swarm::world swarm::warnings GTest::gtest_main)
gtest_discover_tests(oracle_tests TEST_PREFIX "unit_")

# The SVG figures.
add_executable(plot_tests test_plot.cpp)
target_link_libraries(plot_tests PRIVATE swarm::plot swarm::warnings GTest::gtest_main)
gtest_discover_tests(plot_tests TEST_PREFIX "unit_")

# swarm-model in a fresh process: write a random model, inspect it, then a truncated copy
# must be rejected with a non-zero exit and a message naming the problem; --help on every
# subcommand; a mistyped subcommand or a bad value is a usage error (2) naming the valid ones.
add_dependencies(policy_tests swarm_model)
add_test(NAME functional_swarm_model_cli
  COMMAND sh -c "set -e; m=\"$1\"; f=\"$2/functional_swarm_model.model\"; \
    \"$m\" random --out \"$f\" --mission navigate --role uav --agent 0 --agents 3 --obs 18; \
    \"$m\" info \"$f\" | grep -q 'status          valid'; \
    head -c 100 \"$f\" > \"$f.cut\"; \
    if \"$m\" info \"$f.cut\" 2> \"$f.err\"; then exit 1; fi; grep -q truncated \"$f.err\"; \
    \"$m\" --help | grep -q Usage; \"$m\" random --help | grep -q -- --agents; \
    \"$m\" info --help | grep -q -- --config; \"$m\" verify --help | grep -q FILE; \
    rc=0; \"$m\" infoo \"$f\" 2> \"$f.err\" || rc=$?; test $rc -eq 2; \
    grep -q 'valid subcommands: info, verify, random' \"$f.err\"; \
    rc=0; \"$m\" random --out \"$f\" --mission nav --role uav --agent 0 --agents 3 --obs 18 \
      2> /dev/null || rc=$?; test $rc -eq 2; \
    rm -f \"$f\" \"$f.cut\" \"$f.err\""
    sh $<TARGET_FILE:swarm_model> ${CMAKE_CURRENT_BINARY_DIR})
