# Unit tests of the trainer library, and one short real training run.
add_executable(trainer_tests
  test_mlp.cpp
  test_optim.cpp
  test_replay.cpp
  test_learner.cpp
  test_config.cpp
  test_training_run.cpp
  test_cli.cpp
  test_eval.cpp)
target_link_libraries(trainer_tests PRIVATE swarm::trainer swarm::warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
# test_cli.cpp runs the real program.
add_dependencies(trainer_tests swarm-trainer)
target_compile_definitions(trainer_tests PRIVATE
  SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARM_TRAINER_BIN="$<TARGET_FILE:swarm-trainer>")
gtest_discover_tests(trainer_tests TEST_PREFIX "unit_" DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
