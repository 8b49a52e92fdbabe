# swarm-report: docs/results.md and its plots from the runs of scripts/reproduce.sh.
add_executable(swarm-report swarm_report.cpp)
target_link_libraries(swarm-report PRIVATE swarm::plot swarm::warnings CLI11::CLI11
  nlohmann_json::nlohmann_json)
