# Unit tests of the DDS-free deploy library (keys, signatures, checks, atomic store) and of
# what a UAV does with a deployed model (swarm::onboard::ModelInbox).
add_executable(deploy_tests test_deploy.cpp test_model_inbox.cpp)
target_link_libraries(deploy_tests PRIVATE swarm::deploy swarm::onboard_core swarm::policy
                                           swarm::warnings GTest::gtest_main)
target_compile_definitions(deploy_tests PRIVATE
  SWARM_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/navigate"
  SWARM_MODELS="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(deploy_tests TEST_PREFIX "unit_")

# The deploy quickstart of README and docs/deploy.md, as written (issue 23): keygen makes
# the missing ops/ folder (0700); a deploy with no UAV listening names the domain it tried
# and the --operator-key the UAVs need (exit 1); swarm-onboard makes its missing
# --model-store, takes the deployed model into it, and refuses a store it cannot make
# (exit 2, naming it). Its own domain (SWARM_TEST_DOMAIN_BASE and the PID) and topic prefix.
if(TARGET swarm_onboard AND TARGET swarm_ctl)
  add_test(NAME functional_deploy_quickstart
    COMMAND sh -c "set -e; bin=\"$1\"; src=\"$2\"; w=\"$3/functional_deploy_quickstart\"; rm -rf \"$w\"; \
      mkdir -p \"$w/new\"; cd \"$w\"; \
      d=$(( (\${SWARM_TEST_DOMAIN_BASE:-0} + ($$ % 19) * 12 + 8) % 233 )); \
      net=\"--domain $d --topic-prefix functional_deploy_quickstart_\"; \
      \"$bin/swarm-ctl\" keygen --out ops/alice > /dev/null; \
      test -f ops/alice.key; test -f ops/alice.pub; test \"$(stat -c %a ops)\" = 700; \
      \"$bin/swarm-model\" random --out new/agent0.actor --mission navigate --role uav --agent 0 \
        --agents 3 --obs 18 > /dev/null; \
      rc=0; \"$bin/swarm-ctl\" $net --timeout 1 deploy --models new --key ops/alice.key --version 1 \
        > out.txt 2> err.txt || rc=$?; test $rc -eq 1; \
      grep -q \"did not answer within 1.0 s on DDS domain $d\" err.txt; \
      grep -q -- \"--domain $d --operator-key ops/alice.pub --model-store DIR\" err.txt; \
      rc=0; \"$bin/swarm-onboard\" --uav 0 --model \"$src/models/navigate/agent0.actor\" $net \
        --operator-key ops/alice.pub --model-store /proc/no/store 2> err.txt || rc=$?; test $rc -eq 2; \
      grep -q -- '--model-store.*/proc/no/store: cannot create the directory' err.txt; \
      \"$bin/swarm-onboard\" --uav 0 --model \"$src/models/navigate/agent0.actor\" $net \
        --operator-key ops/alice.pub --model-store store/uav0 > onboard.txt 2>&1 & uav=$!; \
      trap 'kill $uav 2> /dev/null || true' EXIT; \
      rc=0; \"$bin/swarm-ctl\" $net --timeout 30 deploy --models new --key ops/alice.key --version 1 \
        > out.txt 2> err.txt || rc=$?; \
      if [ $rc -ne 0 ]; then cat out.txt err.txt onboard.txt; exit 1; fi; \
      grep -Eq '^uav0=(active|staged)$' out.txt; test -f store/uav0/agent0.actor; \
      cmp -s new/agent0.actor store/uav0/agent0.actor; \
      kill $uav; wait $uav || true; cd /; rm -rf \"$w\"; echo PASS"
    sh $<TARGET_FILE_DIR:swarm_ctl> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(functional_deploy_quickstart PROPERTIES TIMEOUT 90 LABELS dds
    ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/swarm_profiles.xml"
    PASS_REGULAR_EXPRESSION "PASS")
endif()
