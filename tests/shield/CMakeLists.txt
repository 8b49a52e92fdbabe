# Unit tests of the collision shield: encounters that collide without it and never overlap
# with it, configuration errors, determinism, no allocation in filter().
# ../support/alloc_counter.cpp replaces the global operator new to count allocations.
add_executable(shield_tests
  test_shield.cpp
  test_crowd.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/alloc_counter.cpp)
target_include_directories(shield_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(shield_tests PRIVATE swarm::shield swarm::warnings GTest::gtest_main)
gtest_discover_tests(shield_tests TEST_PREFIX "unit_" DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)
