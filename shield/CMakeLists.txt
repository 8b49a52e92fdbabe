# The collision shield: a safety filter between the actor and the world (no DDS). Used by
# swarm-trainer eval and by swarm-onboard, so both fly the same filtered actions.
add_library(swarm_shield
  src/shield.cpp
  src/params.cpp
  src/floor.cpp
)
add_library(swarm::shield ALIAS swarm_shield)
target_include_directories(swarm_shield PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_shield PUBLIC swarm::world PRIVATE swarm::warnings)
target_compile_options(swarm_shield PRIVATE -O3)

# swarm-shield bench: time per filter() call for navigate N = 3, 10, 30 and roundup.
add_executable(swarm_shield_tool tools/swarm_shield.cpp)
set_target_properties(swarm_shield_tool PROPERTIES OUTPUT_NAME swarm-shield)
target_link_libraries(swarm_shield_tool PRIVATE swarm::shield swarm::warnings swarm::cli)
target_compile_options(swarm_shield_tool PRIVATE -O3)
