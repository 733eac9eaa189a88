include(GoogleTest)
find_package(GTest REQUIRED)

# Unit tests, one binary; tests mirror the source folders.
add_executable(bipedevo_tests
  test_main.cpp
  common/biped_test.cpp
  common/genome_test.cpp
  common/rhythm_generator_test.cpp
  common/wire_codec_test.cpp
  master/ga_test.cpp
  master/run_state_test.cpp)
target_include_directories(bipedevo_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bipedevo_tests PRIVATE bipedevo::master GTest::gtest GTest::gmock)
gtest_discover_tests(bipedevo_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# End-to-end tests: real master and worker processes.
add_test(NAME service_e2e
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/service_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status>)
set_tests_properties(service_e2e PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_e2e
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status>)
set_tests_properties(cli_e2e PROPERTIES LABELS e2e TIMEOUT 300)

# The Python tools (gait metrics on synthetic traces) and a short experiment end to end.
add_test(NAME gait_metrics COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/gait_test.py)
set_tests_properties(gait_metrics PROPERTIES LABELS unit)
add_test(NAME experiment_e2e
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/experiment_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status>)
set_tests_properties(experiment_e2e PROPERTIES LABELS e2e TIMEOUT 600)

# Cluster tests: a real single-node Slurm, and a multi-host run in network namespaces (root).
add_test(NAME slurm_cluster
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status>)
set_tests_properties(slurm_cluster PROPERTIES LABELS cluster TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME multihost_netns
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/multihost_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status>)
set_tests_properties(multihost_netns PROPERTIES LABELS cluster TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME k8s_manifests COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/k8s/validate.sh)
set_tests_properties(k8s_manifests PROPERTIES LABELS cluster TIMEOUT 600)
add_test(NAME curve_e2e
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/curve_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status>)
set_tests_properties(curve_e2e PROPERTIES LABELS e2e TIMEOUT 300)

# Hostile input at the master and at a worker, from a rogue peer, during a real run.
add_executable(bipedevo-rogue-peer e2e/rogue_peer.cpp)
target_link_libraries(bipedevo-rogue-peer PRIVATE bipedevo::common cppzmq)
add_test(NAME hostile_e2e
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/hostile_test.sh $<TARGET_FILE:bipedevo-master>
          $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status> $<TARGET_FILE:bipedevo-rogue-peer>)
set_tests_properties(hostile_e2e PROPERTIES LABELS e2e TIMEOUT 300)

# libFuzzer on the message handling, for a bounded time (tests/fuzz/run.sh builds it with clang).
add_executable(bipedevo-fuzz-seeds fuzz/seeds_main.cpp)
target_link_libraries(bipedevo-fuzz-seeds PRIVATE bipedevo::common)
add_test(NAME fuzz_messages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh)
set_tests_properties(fuzz_messages PROPERTIES LABELS fuzz TIMEOUT 900 ENVIRONMENT "FUZZ_SECONDS=60")
