# Unit tests of the DDS-free deploy library (keys, signatures, checks, atomic store) and of
# what a UAV does with a deployed model (swarm::onboard::ModelInbox).
add_executable(deploy_tests test_deploy.cpp test_model_inbox.cpp)
target_link_libraries(deploy_tests PRIVATE swarm::deploy swarm::onboard_core swarm::policy
                                           swarm::warnings GTest::gtest_main)
target_compile_definitions(deploy_tests PRIVATE
  SWARM_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/navigate"
  SWARM_MODELS="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(deploy_tests TEST_PREFIX "unit_")
