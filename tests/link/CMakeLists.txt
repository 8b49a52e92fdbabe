# Unit tests of the plain message library: the checks of every message received over DDS
# and the rate limit of the log lines that input can trigger.
add_executable(link_tests test_validate.cpp)
target_link_libraries(link_tests PRIVATE swarm::link swarm::warnings GTest::gtest_main)
gtest_discover_tests(link_tests TEST_PREFIX "unit_")
