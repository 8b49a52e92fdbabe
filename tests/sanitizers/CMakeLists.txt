# Only in the ThreadSanitizer build (scripts/check.sh tsan): a deliberate data race between
# a Fast DDS listener thread and main, which TSan must report with tests/sanitizers/tsan.supp
# in force, and the same program without the race, which must stay clean.
add_executable(tsan_race tsan_race.cpp)
target_link_libraries(tsan_race PRIVATE swarm::dds CLI11::CLI11 swarm::warnings)
foreach(mode race inversion clean)
  add_test(NAME tsan_race_${mode}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tsan_race_test.sh $<TARGET_FILE:tsan_race>
            ${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp ${mode})
  set_tests_properties(tsan_race_${mode} PROPERTIES TIMEOUT 120 LABELS "dds;tsan"
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()

# What the tsan stage of scripts/check.sh builds (one target, so make builds it all in
# parallel): the programs with threads of their own that its tests run (the loopback tests'
# processes and helpers, swarm-model for their random models, swarm-trainer for their
# lockstep comparison), the onboard and ground-station unit tests, and tsan_race.
add_custom_target(swarm_tsan_programs)
add_dependencies(swarm_tsan_programs swarm_groundstation swarm_onboard swarm_ctl swarm_model
  swarm-trainer loopback_fault_uav loopback_fault_gs onboard_gs_tests tsan_race)
