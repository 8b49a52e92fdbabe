# The ground station: swarm_gs_core (mission run, loop, outputs, child processes; no DDS),
# its DDS adapter, swarm-groundstation, and the operator tool swarm-ctl.
add_library(swarm_gs_core STATIC
  src/run_config.cpp
  src/mission_run.cpp
  src/controller.cpp
  src/outputs.cpp
  src/launcher.cpp)
add_library(swarm::gs_core ALIAS swarm_gs_core)
target_include_directories(swarm_gs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The episode contract (seed rule, metrics, success, trajectory rows) comes from swarm::world.
target_link_libraries(swarm_gs_core
  PUBLIC swarm::link swarm::world swarm::shield
  PRIVATE swarm::plot nlohmann_json::nlohmann_json swarm::warnings)

add_library(swarm_gs_dds STATIC src/gs_node.cpp)
add_library(swarm::gs_dds ALIAS swarm_gs_dds)
target_link_libraries(swarm_gs_dds PUBLIC swarm::gs_core swarm::dds PRIVATE swarm::warnings)

add_executable(swarm_groundstation src/main.cpp)
set_target_properties(swarm_groundstation PROPERTIES OUTPUT_NAME swarm-groundstation)
target_link_libraries(swarm_groundstation PRIVATE swarm::gs_dds swarm::process swarm::policy swarm::cli
                                          swarm::warnings)

add_executable(swarm_ctl src/ctl_main.cpp)
set_target_properties(swarm_ctl PROPERTIES OUTPUT_NAME swarm-ctl)
target_link_libraries(swarm_ctl PRIVATE swarm::dds swarm::world swarm::cli swarm::warnings)
