# The DDS adapter every process shares: QoS file lookup, the participant with all topics,
# conversions between the generated types (swarm::idl) and the plain messages (swarm::link).
add_library(swarm_dds STATIC src/participant.cpp src/convert.cpp)
add_library(swarm::dds ALIAS swarm_dds)
target_include_directories(swarm_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_dds PUBLIC swarm::idl swarm::link PRIVATE swarm::warnings)
