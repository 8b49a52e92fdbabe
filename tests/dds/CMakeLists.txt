# Loopback DDS tests: fresh processes on this host only, each test on its own domain and
# topic prefix (tests/dds/loopback_test.py). They need the programs below to be built.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(loopback_fault_uav fault_uav.cpp)
target_link_libraries(loopback_fault_uav PRIVATE swarm::dds CLI11::CLI11 swarm::warnings)
add_executable(loopback_fault_gs fault_gs.cpp)
target_link_libraries(loopback_fault_gs PRIVATE swarm::dds CLI11::CLI11 swarm::warnings)

foreach(name navigate3 roundup4 late_onboard killed_onboard corrupt_model bad_actions replace
    interrupt bad_mission)
  add_test(NAME loopback_${name}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/loopback_test.py
            ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${name})
  set_tests_properties(loopback_${name} PROPERTIES TIMEOUT 90 LABELS dds
    FAIL_REGULAR_EXPRESSION "FAIL ")
endforeach()
