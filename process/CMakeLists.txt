# Process plumbing shared by the programs: the one SIGINT/SIGTERM watcher, real-time
# scheduling (--rt-priority). No DDS.
add_library(swarm_process STATIC src/signals.cpp src/realtime.cpp)
add_library(swarm::process ALIAS swarm_process)
target_include_directories(swarm_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(swarm_process PUBLIC Threads::Threads PRIVATE swarm::warnings)
