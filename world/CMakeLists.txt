# The world library: physics, observations, rewards, metrics, mission YAML, and the
# episode contract (seed rule, metric accumulator, success rule, trajectory CSV row). No DDS.
add_library(swarm_world
  src/world.cpp
  src/local_observation.cpp
  src/rng.cpp
  src/config.cpp
  src/closest.cpp
  src/episode.cpp
  src/file.cpp
  src/groups.cpp
  src/groups_navigate.cpp
)
add_library(swarm::world ALIAS swarm_world)
target_include_directories(swarm_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_world PUBLIC yaml-cpp PRIVATE swarm::warnings)
target_compile_options(swarm_world PRIVATE -O3)

add_executable(swarm-sim tools/swarm_sim.cpp)
target_link_libraries(swarm-sim PRIVATE swarm::world swarm::warnings swarm::cli
  nlohmann_json::nlohmann_json)
