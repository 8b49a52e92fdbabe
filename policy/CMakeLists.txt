# The actor network and its model file. Pure C++ with Eigen, and swarm::world for its
# SplitMix64 and file reader; no DDS.
add_library(swarm_policy
  src/actor.cpp
  src/model_file.cpp
  src/model_set.cpp)
add_library(swarm::policy ALIAS swarm_policy)
target_include_directories(swarm_policy PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(swarm_policy
  PUBLIC Eigen3::Eigen swarm::world  # model_set.hpp speaks of world::Observation
  PRIVATE swarm::warnings)

# swarm-model: inspect, verify and make model files.
add_executable(swarm_model tools/swarm_model_main.cpp)
set_target_properties(swarm_model PROPERTIES OUTPUT_NAME swarm-model)
target_link_libraries(swarm_model PRIVATE swarm::policy swarm::cli swarm::warnings)
