# Unit tests of the pure libraries owned here: the actor and its model file.
add_executable(policy_tests
  test_model_file.cpp
  test_actor_runner.cpp)
target_link_libraries(policy_tests PRIVATE swarm::policy swarm::warnings GTest::gtest_main)
gtest_discover_tests(policy_tests TEST_PREFIX "unit_")
