# Loopback DDS tests: fresh processes on this host only, each test on its own domain and
# topic prefix (tests/dds/loopback_test.py). They need the programs below to be built.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(loopback_fault_uav fault_uav.cpp)
target_link_libraries(loopback_fault_uav PRIVATE swarm::dds CLI11::CLI11 swarm::warnings)
add_executable(loopback_fault_gs fault_gs.cpp)
target_link_libraries(loopback_fault_gs PRIVATE swarm::dds CLI11::CLI11 swarm::warnings)

add_executable(loopback_forge forge.cpp)
target_link_libraries(loopback_forge PRIVATE swarm::dds CLI11::CLI11 swarm::warnings)

# The generated <-> plain conversions through a serialized sample (no participant).
add_executable(convert_tests test_convert.cpp)
target_link_libraries(convert_tests PRIVATE swarm::dds swarm::warnings GTest::gtest_main)
gtest_discover_tests(convert_tests TEST_PREFIX "unit_")

# Who may say what without DDS Security, ground station lost, UAV restarted (trust_test.py).
foreach(name forged_uav forged_gs gs_lost gs_paused_ready gs_paused_flying rejoin_realtime
    rejoin_lockstep conflict_lockstep conflict_realtime restart_in_lease)
  add_test(NAME trust_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/trust_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(trust_${name} PROPERTIES TIMEOUT 120 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()

foreach(name navigate3 roundup4 late_onboard killed_onboard corrupt_model bad_actions replace
    interrupt bad_mission ctl_answers no_onboard two_targets two_targets_trained bad_out
    second_gs settings)
  add_test(NAME loopback_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/loopback_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(loopback_${name} PROPERTIES TIMEOUT 90 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()

# One shared actor for any swarm size (tests/dds/shared_test.py, issue 19): lockstep equals
# swarm-trainer eval at N = 3, 12 and 30 (the shipped actor); another observation refused naming both.
foreach(name navigate3 navigate12 navigate30 refused)
  add_test(NAME shared_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/shared_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(shared_${name} PROPERTIES TIMEOUT 180 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()

# Nothing of Fast DDS in /dev/shm while a mission flies (no shared-memory transport, no data
# sharing): a private mount namespace with an empty tmpfs there (root, as CI).
add_test(NAME loopback_no_shm
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/no_shm_test.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} 231)
set_tests_properties(loopback_no_shm PROPERTIES TIMEOUT 90 LABELS dds FAIL_REGULAR_EXPRESSION "FAIL ")

# Scale of the runtime (tests/dds/scale_test.py): limits, several UAVs per process, one
# UAV's failure, the Discovery Server, SCHED_FIFO (--rt-priority); small missions.
foreach(name too_large packed uav_failure discovery_server ctl_discovery_server rt_priority)
  add_test(NAME scale_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scale_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(scale_${name} PROPERTIES TIMEOUT 120 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()

# DDS Security: keystores made at test time in the build tree (never committed), by the
# project's own tool; one more keystore with a foreign CA for the rogue tests.
set(SWARM_TEST_KEYS ${CMAKE_BINARY_DIR}/test-keys)
add_test(NAME secure_keys
  COMMAND sh -c "rm -rf '${SWARM_TEST_KEYS}' && '${CMAKE_SOURCE_DIR}/scripts/swarm-keys' init '${SWARM_TEST_KEYS}/main' --uavs 4 && '${CMAKE_SOURCE_DIR}/scripts/swarm-keys' init '${SWARM_TEST_KEYS}/foreign' --uavs 1")
set_tests_properties(secure_keys PROPERTIES TIMEOUT 120 FIXTURES_SETUP secure_keys LABELS dds)

add_executable(secure_tests test_secure.cpp)
target_link_libraries(secure_tests PRIVATE swarm::gs_dds swarm::warnings GTest::gtest_main)
target_compile_definitions(secure_tests PRIVATE SWARM_TEST_KEYS="${SWARM_TEST_KEYS}")
gtest_discover_tests(secure_tests TEST_PREFIX "secure_"
  PROPERTIES FIXTURES_REQUIRED secure_keys LABELS dds TIMEOUT 90)

# Whole missions with DDS Security (tests/dds/secure_test.py): lockstep equality, and
# models deployed over the air (docs/deploy.md); loopback_deploy_forge sends the bad ones.
add_executable(loopback_deploy_forge deploy_forge.cpp)
target_link_libraries(loopback_deploy_forge PRIVATE swarm::dds swarm::deploy swarm::cli
                                                    swarm::warnings)
# idle_stop: an idle secure onboard exits promptly on SIGTERM and uses little CPU.
# unicast_discovery: no metatraffic multicast socket; 3 secure UAVs started at once fly.
foreach(name lockstep deploy_fly deploy_refused idle_stop unicast_discovery)
  add_test(NAME secure_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/secure_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${SWARM_TEST_KEYS}/main ${name})
  set_tests_properties(secure_${name} PROPERTIES TIMEOUT 200 LABELS dds
    FIXTURES_REQUIRED secure_keys FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()

# The live map in headless Chromium (skipped, exit 77, only where Chromium is missing).
# Debian's python3-selenium is on the system interpreter's path, not a virtualenv's.
find_program(SWARM_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SWARM_SYSTEM_PYTHON3)
  set(SWARM_SYSTEM_PYTHON3 ${Python3_EXECUTABLE})
endif()
add_test(NAME browser_live_map
  COMMAND ${SWARM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser_map_test.py
          ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(browser_live_map PROPERTIES TIMEOUT 200 LABELS "dds;browser"
  SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "FAIL ")
add_test(NAME browser_live_map_recon
  COMMAND ${SWARM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser_map_test.py
          ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} recon)
set_tests_properties(browser_live_map_recon PROPERTIES TIMEOUT 200 LABELS "dds;browser"
  SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "FAIL ")

# Reconnaissance missions (tests/dds/recon_test.py): flown with the shipped navigate actors
# and equal to swarm-trainer eval; a UAV lost and the points planned again for the others;
# 6 UAVs: 3-UAV models refused, models/navigate6 flown as eval flies them; 6 and 12 UAVs
# flown by the one shared actor (models/navigate_shared), as eval flies them.
foreach(name fly lost six shared)
  add_test(NAME recon_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/recon_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(recon_${name} PROPERTIES TIMEOUT 150 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()
# Reconnaissance in groups of three (tests/dds/recon_groups_test.py): 6 UAVs flown by the
# 3-UAV navigate actors in two groups, equal to swarm-trainer eval; a UAV lost, the others
# re-planned in the same groups; 6 UAVs in groups of one, each on its assigned point.
foreach(name fly lost assigned)
  add_test(NAME recon_groups_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/recon_groups_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(recon_groups_${name} PROPERTIES TIMEOUT 180 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()
