# Unit tests of the world library, and the conformance replay of every golden episode.
add_executable(world_tests test_world.cpp test_config.cpp test_alloc_reward.cpp test_config_strict.cpp
  test_limits.cpp test_episode.cpp test_spawn_floor.cpp test_groups.cpp test_groups_navigate.cpp
  test_spawn_separation.cpp test_local_obs.cpp)
target_link_libraries(world_tests PRIVATE swarm::world swarm::warnings GTest::gtest_main)
target_compile_definitions(world_tests PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(world_tests)

# Golden episodes (tests/data/conformance/README.md says where they come from).
file(GLOB golden_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/conformance/*.json)
foreach(golden ${golden_files})
  get_filename_component(name ${golden} NAME_WE)
  add_test(NAME conformance_replay_${name} COMMAND swarm-sim replay --check ${golden})
endforeach()

# The replay check is exact: one ulp of change in a position, a reward or (float32) an
# observation of a golden file must fail it.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME conformance_replay_detects_one_ulp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_detects_one_ulp.py
    $<TARGET_FILE:swarm-sim> ${PROJECT_SOURCE_DIR}/tests/data/conformance/spread_05.json
    ${CMAKE_CURRENT_BINARY_DIR}/replay_ulp)

# swarm-sim spawns (docs/results/spawns/overlaps.txt): with pads 0.45 m apart (more than two
# radii of 0.15 m) no reset starts overlapping; with MPE spawns some do; --help names --resets.
add_test(NAME functional_sim_spawns
  COMMAND sh -c "set -e; s=\"$1\"; m=\"$2/config/missions/reconnaissance6.yaml\"; \
    \"$s\" spawns --mission \"$m\" --resets 500 | grep -q ' 500 resets .*: 0 start with'; \
    \"$s\" spawns --mission \"$m\" --resets 500 --spawn-separation 0 | grep -q ': [1-9][0-9]* start with'; \
    \"$s\" spawns --help | grep -q -- --resets"
    sh $<TARGET_FILE:swarm-sim> ${PROJECT_SOURCE_DIR})
