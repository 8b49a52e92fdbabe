# The offline trainer: MLP, Adam, replay, MADDPG/DDPG learner, training loop, evaluation
# rollouts (shared with the ground station), new examples for model files (reexample) and the
# swarm-trainer CLI. No DDS.
add_library(swarm_trainer
  src/mlp.cpp
  src/optim.cpp
  src/replay.cpp
  src/config.cpp
  src/learner.cpp
  src/train.cpp
  src/rollout.cpp
  src/bench.cpp
  src/oracle.cpp
  src/recon_eval.cpp
  src/reexample.cpp
  src/shared_learner.cpp
  src/shared_train.cpp
)
add_library(swarm::trainer ALIAS swarm_trainer)
target_include_directories(swarm_trainer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(Threads REQUIRED)
target_link_libraries(swarm_trainer
  PUBLIC swarm::world swarm::plan swarm::policy swarm::shield Eigen3::Eigen yaml-cpp
  PRIVATE swarm::plot swarm::warnings nlohmann_json::nlohmann_json Threads::Threads)
# The instruction set is chosen for the whole build in the root CMakeLists (SWARM_ARCH).
target_compile_options(swarm_trainer PRIVATE -O3)

add_executable(swarm-trainer src/main.cpp)
target_link_libraries(swarm-trainer PRIVATE swarm::trainer swarm::warnings swarm::cli)
# The commit goes into every model file the trainer writes.
target_compile_definitions(swarm-trainer PRIVATE SWARM_GIT_COMMIT="${SWARM_GIT_COMMIT}")
