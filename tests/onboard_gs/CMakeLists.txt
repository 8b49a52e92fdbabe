# Unit tests of the DDS-free cores of the onboard process and the ground station.
# ../support/alloc_counter.cpp counts every allocation (C allocation functions, operator new,
# Eigen); tests/support/test_alloc_counter.cpp (in policy_tests) proves it.
add_executable(onboard_gs_tests
  ${PROJECT_SOURCE_DIR}/tests/support/alloc_counter.cpp
  test_agent.cpp
  test_shared_agent.cpp
  test_mission_run.cpp
  test_controller.cpp
  test_run_config.cpp
  test_sender_book.cpp
  test_recon.cpp
  test_uav_list.cpp
  test_navgroups.cpp)
target_link_libraries(onboard_gs_tests PRIVATE
  swarm::onboard_core swarm::gs_core swarm::policy swarm::world
  nlohmann_json::nlohmann_json swarm::warnings GTest::gtest_main)
target_include_directories(onboard_gs_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gtest_discover_tests(onboard_gs_tests TEST_PREFIX "unit_")

# The live map's Host check (groundstation/src/map_server.cpp), apart: it links cpp-httplib.
add_executable(gs_map_tests test_map_server.cpp)
target_link_libraries(gs_map_tests PRIVATE swarm::gs_map swarm::warnings GTest::gtest_main)
gtest_discover_tests(gs_map_tests TEST_PREFIX "unit_")
