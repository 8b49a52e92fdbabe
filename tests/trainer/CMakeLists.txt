# Unit tests of the trainer library, and one short real training run.
add_executable(trainer_tests
  test_mlp.cpp
  test_optim.cpp
  test_replay.cpp
  test_learner.cpp
  test_config.cpp
  test_training_run.cpp)
target_link_libraries(trainer_tests PRIVATE swarm::trainer swarm::warnings GTest::gtest_main)
target_compile_definitions(trainer_tests PRIVATE
  SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(trainer_tests TEST_PREFIX "unit_" DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
