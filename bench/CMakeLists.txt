# swarm-bench: speed of the DDS runtime (round trip, closed-loop step, inference).
add_executable(swarm_bench src/bench_main.cpp)
set_target_properties(swarm_bench PROPERTIES OUTPUT_NAME swarm-bench)
target_link_libraries(swarm_bench PRIVATE swarm::dds swarm::policy swarm::cli swarm::process swarm::warnings)
