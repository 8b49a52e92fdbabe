# Deploying models over the air, without DDS: the operator's Ed25519 keys, signing and
# checking a model file for one UAV, storing it atomically. Ed25519 from Debian's libsodium
# (libsodium-dev, found with pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

add_library(swarm_deploy STATIC src/deploy.cpp)
add_library(swarm::deploy ALIAS swarm_deploy)
target_include_directories(swarm_deploy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_deploy PUBLIC swarm::policy swarm::world
                                   PRIVATE PkgConfig::SODIUM swarm::warnings)
