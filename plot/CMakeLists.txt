# SVG figures (trajectories, reward curves) written with plain streams: no dependencies
# beyond the world's types.
add_library(swarm_plot
  src/svg.cpp)
add_library(swarm::plot ALIAS swarm_plot)
target_include_directories(swarm_plot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(swarm_plot PUBLIC swarm::world PRIVATE swarm::warnings)
