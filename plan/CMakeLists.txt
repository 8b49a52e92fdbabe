# Mission planning before the flight (no DDS): reconnaissance coverage points over a polygon
# and the mission file's `reconnaissance:` section. Used by the ground station and by
# swarm-trainer eval, so a lockstep mission and the offline figure fly the same points.
add_library(swarm_plan
  src/coverage.cpp
  src/recon_config.cpp
)
add_library(swarm::plan ALIAS swarm_plan)
target_include_directories(swarm_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_plan PUBLIC swarm::world PRIVATE swarm::warnings)
target_compile_options(swarm_plan PRIVATE -O3)
