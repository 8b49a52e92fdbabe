# The ground station: swarm_gs_core (mission run, loop, outputs, child processes; no DDS),
# its DDS adapter, swarm-groundstation, and the operator tool swarm-ctl.
add_library(swarm_gs_core STATIC
  src/run_config.cpp
  src/mission_run.cpp
  src/sender_book.cpp
  src/controller.cpp
  src/outputs.cpp
  src/launcher.cpp
  src/live_map.cpp
  src/recon.cpp)
add_library(swarm::gs_core ALIAS swarm_gs_core)
target_include_directories(swarm_gs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The episode contract (seed rule, metrics, success, trajectory rows) comes from swarm::world.
target_link_libraries(swarm_gs_core
  PUBLIC swarm::link swarm::world swarm::shield swarm::plan
  # trainer: the scripted fleeing targets of eval --target flee (trainer::oracle_actions).
  PRIVATE swarm::trainer swarm::plot nlohmann_json::nlohmann_json swarm::warnings)

# The live map over HTTP (cpp-httplib from Debian, found with pkg-config for its flags); the
# page (groundstation/web) is embedded in the binary. No DDS in it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
set(web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/map.js
              ${CMAKE_CURRENT_SOURCE_DIR}/web/map.css)
set(web_out ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${web_out} ${CMAKE_CURRENT_BINARY_DIR}/web_assets.hpp
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUT=${web_out}
          -DOUT_HEADER=${CMAKE_CURRENT_BINARY_DIR}/web_assets.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/web/embed.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/web/embed.cmake
  COMMENT "Embedding the live map page")
add_library(swarm_gs_map STATIC src/map_server.cpp ${web_out})
add_library(swarm::gs_map ALIAS swarm_gs_map)
target_include_directories(swarm_gs_map PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(swarm_gs_map PUBLIC swarm::gs_core
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json swarm::warnings)

add_library(swarm_gs_dds STATIC src/gs_node.cpp)
add_library(swarm::gs_dds ALIAS swarm_gs_dds)
target_link_libraries(swarm_gs_dds PUBLIC swarm::gs_core swarm::dds PRIVATE swarm::warnings)

add_executable(swarm_groundstation src/main.cpp)
set_target_properties(swarm_groundstation PROPERTIES OUTPUT_NAME swarm-groundstation)
target_link_libraries(swarm_groundstation PRIVATE swarm::gs_dds swarm::gs_map swarm::process
                                          swarm::policy swarm::cli swarm::warnings)

add_executable(swarm_ctl src/ctl_main.cpp src/ctl_deploy.cpp)
set_target_properties(swarm_ctl PROPERTIES OUTPUT_NAME swarm-ctl)
target_link_libraries(swarm_ctl PRIVATE swarm::dds swarm::world swarm::deploy swarm::cli
                                        swarm::warnings)
