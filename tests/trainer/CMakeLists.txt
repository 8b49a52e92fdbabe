# Unit tests of the trainer library, and one short real training run.
add_executable(trainer_tests
  test_mlp.cpp
  test_optim.cpp
  test_replay.cpp
  test_learner.cpp
  test_config.cpp
  test_training_run.cpp
  test_cli.cpp
  test_eval.cpp
  test_eval_navgroups.cpp
  test_shared.cpp
  test_reexample.cpp)
target_link_libraries(trainer_tests PRIVATE swarm::trainer swarm::warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
# test_cli.cpp runs the real program.
add_dependencies(trainer_tests swarm-trainer)
target_compile_definitions(trainer_tests PRIVATE
  SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARM_TRAINER_BIN="$<TARGET_FILE:swarm-trainer>")
gtest_discover_tests(trainer_tests TEST_PREFIX "unit_" DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

# A navigate mission with N UAVs flown with models made for another N is refused before
# anything runs, naming both counts (issue 11 part 3): swarm-trainer eval, and the ground
# station with --launch-onboard (refused before it joins any DDS domain).
add_test(NAME functional_eval_refuses_models_of_another_n
  COMMAND sh -c "set -e; rc=0; \"$1\" eval --models \"$2/models/navigate\" \
      --mission \"$2/config/missions/navigate6.yaml\" --episodes 1 2> \"$3/n_mismatch.err\" || rc=$?; \
    test $rc -ne 0; grep -q '3 model files (trained for 3 UAVs) but .*navigate6.yaml has 6 UAVs' \"$3/n_mismatch.err\""
    sh $<TARGET_FILE:swarm-trainer> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# In groups of three (world.group_size) the mission takes 3-UAV models, and refuses 6-UAV ones.
add_test(NAME functional_eval_groups_refuse_models_of_another_n
  COMMAND sh -c "set -e; rc=0; \"$1\" eval --models \"$2/models/navigate6\" \
      --mission \"$2/config/missions/reconnaissance6_groups.yaml\" --episodes 1 2> \"$3/g_mismatch.err\" || rc=$?; \
    test $rc -ne 0; grep -q '6 model files (trained for 6 UAVs) but .*reconnaissance6_groups.yaml flies 6 UAVs in groups of 3; each group has 3 UAVs' \"$3/g_mismatch.err\""
    sh $<TARGET_FILE:swarm-trainer> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
if(TARGET swarm_groundstation)
  add_test(NAME functional_groundstation_refuses_models_of_another_n
    COMMAND sh -c "set -e; rc=0; \"$1\" --mission \"$2/config/missions/navigate6.yaml\" --launch-onboard \
        --models \"$2/models/navigate\" 2> \"$3/gs_n_mismatch.err\" || rc=$?; \
      test $rc -ne 0; grep -q '3 model files (trained for 3 UAVs) but .*navigate6.yaml has 6 UAVs' \"$3/gs_n_mismatch.err\"; \
      rc=0; \"$1\" --mission \"$2/config/missions/navigate6.yaml\" --require-models \"$2/models/navigate\" \
        2> \"$3/gs_n_mismatch.err\" || rc=$?; \
      test $rc -ne 0; grep -q '3 model files (trained for 3 UAVs) but .*navigate6.yaml has 6 UAVs' \"$3/gs_n_mismatch.err\""
      sh $<TARGET_FILE:swarm_groundstation> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
endif()

# swarm-trainer reexample in a fresh process, on a copy of models/navigate1: new examples
# (32, printed), the same flight as the original (eval prints the same table: the weights
# are unchanged), --help names --episodes, and a missing folder is a usage error (2).
add_test(NAME functional_trainer_reexample
  COMMAND sh -c "set -e; t=\"$1\"; d=\"$3/reexample_navigate1\"; rm -rf \"$d\"; cp -r \"$2/models/navigate1\" \"$d\"; \
    \"$t\" reexample \"$d\" --episodes 3 > \"$d.out\"; grep -q 'agent0.actor: 32 examples, format version 2' \"$d.out\"; \
    \"$t\" eval --models \"$2/models/navigate1\" --episodes 20 > \"$d.a\"; \"$t\" eval --models \"$d\" --episodes 20 > \"$d.b\"; \
    cmp \"$d.a\" \"$d.b\"; \"$t\" reexample --help | grep -q -- --episodes; \
    rc=0; \"$t\" reexample \"$d.missing\" 2> /dev/null || rc=$?; test $rc -eq 2; \
    rm -rf \"$d\" \"$d.out\" \"$d.a\" \"$d.b\""
    sh $<TARGET_FILE:swarm-trainer> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})

# `train` prints the random and no-op policies' mean R before it starts (the same figures
# as `eval --policy random|noop` on those episodes) and when learning starts: after the
# warm-up (100 transitions with batch 32: env step 100, episode 4 of 25 steps), or never
# when the run is shorter than the warm-up (the shipped config's 25,600: episode 1024).
add_test(NAME functional_train_prints_baselines
  COMMAND sh -c "set -e; t=\"$1\"; o=\"$3/functional_train_baselines\"; rm -rf \"$o\" \"$o.yaml\"; \
    sed -e \"s|\\.\\./missions/|$2/config/missions/|\" -e 's/batch_size: 1024/batch_size: 32/' \
      -e 's/warmup: 25600/warmup: 100/' \"$2/config/train/navigate_improved.yaml\" > \"$o.yaml\"; \
    \"$t\" train --config \"$o.yaml\" --episodes 6 --seed 7 --out \"$o\" 2> \"$o.err\"; \
    grep -q 'learning starts after the warm-up of 100 transitions: at env step 100, in episode 4 of 6' \"$o.err\"; \
    for p in random noop; do \
      want=$(\"$t\" eval --models \"$o\" --episodes 300 --seed 7 --policy $p --shield off | \
        awk '/R \\(literature scale\\)/ { printf \"%.2f\", $4 }'); \
      test -n \"$want\"; name=$p; [ $p = noop ] && name=no-op; \
      grep -q \"^baselines on episodes 0-299 of seed 7: .*$name R $want\" \"$o.err\"; \
    done; \
    \"$t\" train --config \"$2/config/train/navigate_improved.yaml\" --episodes 3 --out \"$o\" 2> \"$o.err\"; \
    grep -q 'learning never starts: the warm-up of 25600 transitions (first learning round at env step 25600, episode 1024)' \"$o.err\"; \
    rm -rf \"$o\" \"$o.yaml\" \"$o.err\"; echo PASS"
  sh $<TARGET_FILE:swarm-trainer> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(functional_train_prints_baselines PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "PASS")
