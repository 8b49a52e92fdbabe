# Fuzz targets: one LLVMFuzzerTestOneInput per reader of untrusted input (model files,
# mission and training YAML, every DDS message received). With SWARM_FUZZ (clang) each is
# a libFuzzer program (scripts/check.sh runs them for a bounded time); in every other build
# each is linked with replay_main.cpp. Either way ctest runs each over its committed corpus
# (corpus/<target>/: seeds and every input that ever crashed it), so a crash once found
# stays a regression test in every build.
set(swarm_fuzz_common fuzz_support.hpp)
if(NOT SWARM_FUZZ)
  list(APPEND swarm_fuzz_common replay_main.cpp)
endif()

add_executable(fuzz_model fuzz_model.cpp ${swarm_fuzz_common})
target_link_libraries(fuzz_model PRIVATE swarm::policy swarm::warnings)

add_executable(fuzz_mission fuzz_mission.cpp ${swarm_fuzz_common})
target_link_libraries(fuzz_mission PRIVATE swarm::plan swarm::warnings)

# Only the reader of the trainer library, so the fuzz build does not compile the learner.
add_executable(fuzz_train_config fuzz_train_config.cpp
  ${PROJECT_SOURCE_DIR}/trainer/src/config.cpp ${swarm_fuzz_common})
target_include_directories(fuzz_train_config PRIVATE ${PROJECT_SOURCE_DIR}/trainer/include)
target_link_libraries(fuzz_train_config PRIVATE swarm::world swarm::shield swarm::warnings)

add_executable(fuzz_dds fuzz_dds.cpp ${swarm_fuzz_common})
target_link_libraries(fuzz_dds PRIVATE swarm::dds swarm::warnings)

set(SWARM_FUZZ_TARGETS model mission train_config dds CACHE INTERNAL "")
foreach(t IN LISTS SWARM_FUZZ_TARGETS)
  if(SWARM_FUZZ)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
  add_test(NAME fuzz_corpus_${t}
    COMMAND fuzz_${t} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
endforeach()

# The binary seeds (see make_seeds.cpp); built on request only.
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE swarm::dds swarm::policy swarm::warnings)
