# Tests by kind: unit tests of the pure libraries, loopback DDS tests of the processes.
include(GoogleTest)
add_subdirectory(world)
add_subdirectory(policy)
add_subdirectory(trainer)
add_subdirectory(link)
add_subdirectory(dds)
add_subdirectory(onboard_gs)
add_subdirectory(fuzz)
