# The onboard process: swarm_onboard_core (model, observation, actor, failsafe, deployed
# models; no DDS),
# its DDS adapter, and swarm-onboard.
add_library(swarm_onboard_core STATIC src/agent.cpp src/model_inbox.cpp src/uav_list.cpp)
add_library(swarm::onboard_core ALIAS swarm_onboard_core)
target_include_directories(swarm_onboard_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_onboard_core PUBLIC swarm::link swarm::policy swarm::world swarm::shield
                                                swarm::deploy
                                         PRIVATE swarm::warnings)

add_library(swarm_onboard_dds STATIC src/onboard_node.cpp)
add_library(swarm::onboard_dds ALIAS swarm_onboard_dds)
target_link_libraries(swarm_onboard_dds PUBLIC swarm::onboard_core swarm::dds
                                        PRIVATE swarm::warnings)

add_executable(swarm_onboard src/main.cpp)
set_target_properties(swarm_onboard PROPERTIES OUTPUT_NAME swarm-onboard)
target_link_libraries(swarm_onboard PRIVATE swarm::onboard_dds swarm::process swarm::cli
                                    swarm::warnings)
