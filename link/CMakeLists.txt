# Plain message structs for the core libraries (no Fast DDS include): what the onboard
# process and the ground station exchange, in the IDL's units.
add_library(swarm_link STATIC src/messages.cpp src/validate.cpp)
add_library(swarm::link ALIAS swarm_link)
target_include_directories(swarm_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_link PUBLIC swarm::world PRIVATE swarm::warnings)
