# Tests by kind: unit tests of the pure libraries, loopback DDS tests of the processes,
# fuzz targets over their corpora.
include(GoogleTest)
# The ThreadSanitizer build (scripts/check.sh) runs the tests of the code that has threads
# of its own: the processes (loopback) and the onboard and ground-station cores. The pure
# libraries' tests run under ASan+UBSan; leaving them out keeps CI inside its time.
if(NOT SWARM_SANITIZE STREQUAL "thread")
  add_subdirectory(world)
  add_subdirectory(policy)
  add_subdirectory(trainer)
  add_subdirectory(link)
  add_subdirectory(fuzz)
  add_subdirectory(shield)
  add_subdirectory(plan)
  add_subdirectory(deploy)
endif()
add_subdirectory(dds)
# Multi-host missions in network namespaces: not in the sanitizer builds (time budget).
if(SWARM_SANITIZE STREQUAL "")
  add_subdirectory(netns)
  # scripts/test.sh reruns only the known flakes of tests/known_flakes.txt.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME unit_known_flakes
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_known_flakes.py
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(unit_known_flakes PROPERTIES TIMEOUT 30 FAIL_REGULAR_EXPRESSION "FAIL ")
  add_subdirectory(scripts)
endif()
add_subdirectory(onboard_gs)
# The proof that tests/sanitizers/tsan.supp does not hide our own races.
if(SWARM_SANITIZE STREQUAL "thread")
  add_subdirectory(sanitizers)
endif()
