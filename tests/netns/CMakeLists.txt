# Missions across two network namespaces joined by a veth pair, with packet loss and a link
# cut (tests/netns/netns_test.py). Root only (CI runs as root); skipped with exit 77 and a
# message elsewhere. DDS Security with the keystore of the secure_keys fixture (tests/dds).
# At 30% loss most of a case's time is secure discovery (ready after 12-63 s measured, the
# ground station waits up to 240 s: netns_test.py, READY_TIMEOUT).
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the imported target is per directory
set(SWARM_TEST_KEYS ${CMAKE_BINARY_DIR}/test-keys)
foreach(name lockstep realtime lockstep30 realtime30 cut_lockstep cut_realtime)
  add_test(NAME netns_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${SWARM_TEST_KEYS}/main ${name})
  set_tests_properties(netns_${name} PROPERTIES TIMEOUT 420 LABELS "dds;netns"
    FIXTURES_REQUIRED secure_keys SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()
