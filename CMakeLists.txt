cmake_minimum_required(VERSION 3.22)
project(swarm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every dependency comes from Debian's packages (see scripts/common.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(GTest REQUIRED)

# Instruction set for the whole build (it must be the whole build: Eigen's alignment
# depends on it and Eigen objects cross library boundaries). x86-64-v3 (AVX2 + FMA) makes
# the trainer's matrix products about 2x faster than baseline x86-64, and is a fixed target,
# so training gives the same numbers on every x86-64-v3 CPU (unlike -march=native).
# The default is chosen only when this CPU can run it; -DSWARM_ARCH= turns it off.
if(NOT DEFINED SWARM_ARCH)
  set(SWARM_ARCH "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo cpuinfo)
    if(cpuinfo MATCHES " avx2" AND cpuinfo MATCHES " fma" AND cpuinfo MATCHES " bmi2")
      set(SWARM_ARCH "x86-64-v3")
    endif()
  endif()
endif()
set(SWARM_ARCH "${SWARM_ARCH}" CACHE STRING "-march value for the whole build (empty: compiler default)")
if(SWARM_ARCH)
  add_compile_options(-march=${SWARM_ARCH})
endif()
message(STATUS "swarm: -march=${SWARM_ARCH}")
# No contraction of a*b+c into FMA: the world must compute exactly what the reference
# computes (golden episodes replay bit-exactly). Eigen's kernels use FMA explicitly.
add_compile_options(-ffp-contract=off)

# Checking builds (scripts/check.sh). SWARM_SANITIZE=address: AddressSanitizer + UBSan,
# stopping at the first report; SWARM_SANITIZE=thread: ThreadSanitizer. SWARM_FUZZ=ON (clang,
# with address): libFuzzer coverage on every file, and the targets of tests/fuzz become
# libFuzzer programs, so one build serves the unit tests and the fuzzers. -O1 with line tables
# (-gline-tables-only: file:line in every report's stack, without the cost of full debug
# information in CI's build time; it is the last -g option, so it wins over Debug's -g) keeps
# the stacks readable and the tests quick; a target's own -O3 (world, trainer) still applies.
set(SWARM_SANITIZE "" CACHE STRING "Sanitizer build: address (ASan+UBSan) or thread (TSan)")
option(SWARM_FUZZ "libFuzzer targets (needs clang and SWARM_SANITIZE=address)" OFF)
option(SWARM_TOOLS "Build swarm-bench and swarm-report (no test needs them)" ON)
set(swarm_san_flags "")
if(SWARM_SANITIZE STREQUAL "address")
  set(swarm_san_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined)
elseif(SWARM_SANITIZE STREQUAL "thread")
  set(swarm_san_flags -fsanitize=thread)
elseif(NOT SWARM_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SWARM_SANITIZE must be address, thread or empty, not '${SWARM_SANITIZE}'")
endif()
if(SWARM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT SWARM_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "SWARM_FUZZ needs clang and SWARM_SANITIZE=address "
                        "(-DCMAKE_CXX_COMPILER=clang++-14 -DSWARM_SANITIZE=address)")
  endif()
  list(APPEND swarm_san_flags -fsanitize=fuzzer-no-link)
endif()
if(swarm_san_flags)
  add_compile_options(${swarm_san_flags} -O1 -gline-tables-only -fno-omit-frame-pointer)
  add_link_options(${swarm_san_flags})
  message(STATUS "swarm: checking build: ${swarm_san_flags}")
endif()

# Warnings on every target of ours, applied through this interface target.
add_library(swarm_warnings INTERFACE)
add_library(swarm::warnings ALIAS swarm_warnings)
target_compile_options(swarm_warnings INTERFACE -Wall -Wextra -Wpedantic)

# swarm::cli: CLI11 with the project's exit statuses (cli/include/swarm/cli/parse.hpp).
add_library(swarm_cli INTERFACE)
add_library(swarm::cli ALIAS swarm_cli)
target_include_directories(swarm_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(swarm_cli INTERFACE CLI11::CLI11 swarm::world)  # world::closest_name

# The git commit goes into model files, so a model names the code that made it.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SWARM_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SWARM_GIT_COMMIT)
  set(SWARM_GIT_COMMIT "unknown")
endif()

enable_testing()

add_subdirectory(world)
add_subdirectory(shield)
add_subdirectory(plan)
add_subdirectory(plot)
add_subdirectory(policy)
add_subdirectory(deploy)
add_subdirectory(trainer)
add_subdirectory(idl)
add_subdirectory(link)
add_subdirectory(dds)
add_subdirectory(process)
add_subdirectory(onboard)
add_subdirectory(groundstation)
if(SWARM_TOOLS)
  add_subdirectory(bench)
  add_subdirectory(report)
endif()
add_subdirectory(tests)
