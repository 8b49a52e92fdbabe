# Unit tests of the pure libraries owned here: the actor and its model file.
add_executable(policy_tests
  test_model_file.cpp
  test_actor_runner.cpp)
target_link_libraries(policy_tests PRIVATE swarm::policy swarm::warnings GTest::gtest_main)
gtest_discover_tests(policy_tests TEST_PREFIX "unit_")

# The scripted oracle. oracle.cpp belongs to the trainer library too; it is compiled in
# here so these tests need nothing of the trainer but that one file.
add_executable(oracle_tests
  test_oracle.cpp
  ${PROJECT_SOURCE_DIR}/trainer/oracle.cpp)
target_include_directories(oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/trainer)
target_link_libraries(oracle_tests PRIVATE swarm::world swarm::warnings GTest::gtest_main)
gtest_discover_tests(oracle_tests TEST_PREFIX "unit_")

# The SVG figures.
add_executable(plot_tests test_plot.cpp)
target_link_libraries(plot_tests PRIVATE swarm::plot swarm::warnings GTest::gtest_main)
gtest_discover_tests(plot_tests TEST_PREFIX "unit_")
