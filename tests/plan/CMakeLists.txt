# Unit tests of the coverage planner and of the mission file's `reconnaissance:` section.
add_executable(plan_tests test_coverage.cpp test_recon_config.cpp)
target_link_libraries(plan_tests PRIVATE swarm::plan swarm::warnings GTest::gtest_main)
target_compile_definitions(plan_tests PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(plan_tests TEST_PREFIX "unit_" DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)
