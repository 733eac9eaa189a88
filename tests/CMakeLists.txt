include(GoogleTest)
find_package(GTest REQUIRED)

# Unit tests, one binary; tests mirror the source folders.
add_executable(bipedevo_tests
  test_main.cpp
  common/net/wire_codec_test.cpp
  common/replay/replay_file_test.cpp
  common/sim/biped_world_test.cpp
  common/sim/evaluation_test.cpp
  common/sim/genome_description_test.cpp
  common/sim/gait_descriptors_test.cpp
  common/sim/genome_test.cpp
  common/sim/model_config_test.cpp
  common/sim/rhythm_generator_test.cpp
  common/sim/task_test.cpp
  common/sim/controllers_test.cpp
  common/sim/urdf_body_test.cpp
  common/sim/limbs_test.cpp
  common/util/digest_test.cpp
  dashboard/run_browser_test.cpp
  master/evaluation_service_test.cpp
  master/evolution_test.cpp
  master/fitness_cache_test.cpp
  master/ga_test.cpp
  master/islands_test.cpp
  master/map_elites_test.cpp
  master/cmaes_test.cpp
  master/lease_book_test.cpp
  master/local_evaluator_test.cpp
  master/master_config_test.cpp
  master/owner_turns_test.cpp
  master/zmq_dispatcher_test.cpp
  master/random_test.cpp
  master/result_validation_test.cpp
  master/run_state_test.cpp
  master/status_server_test.cpp
  master/verifier_test.cpp
  master/worker_table_test.cpp
  master/writer_thread_test.cpp
  tools/open_loop_test.cpp
  worker/request_validation_test.cpp)
target_include_directories(bipedevo_tests PRIVATE ${PROJECT_SOURCE_DIR})
# The bodies committed under docs/bodies/ and the runs under data/, read by the tests of bodies beyond the biped.
set_source_files_properties(common/sim/limbs_test.cpp common/sim/urdf_body_test.cpp PROPERTIES
  COMPILE_DEFINITIONS "BIPEDEVO_BODIES_DIR=\"${PROJECT_SOURCE_DIR}/docs/bodies\";BIPEDEVO_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\"")
target_link_libraries(bipedevo_tests PRIVATE bipedevo_run_browser bipedevo::master bipedevo::worker bipedevo::replay bipedevo::open_loop bipedevo::proto GTest::gtest GTest::gmock)
gtest_discover_tests(bipedevo_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The Python package (python/, installed into build/venv): gait metrics on synthetic traces, the
# study files, the champion, the MAP-Elites archive's table, the results page's notes, the figures.
# Each test module runs from the checkout's build, where bipedevo.paths finds the programs.
set(BIPEDEVO_PY_TESTS ${PROJECT_SOURCE_DIR}/python/tests)
function(bipedevo_python_test name module)
  add_test(NAME ${name} COMMAND ${BIPEDEVO_VENV_PYTHON} ${BIPEDEVO_PY_TESTS}/${module}_test.py)
  if(ARGN)
    set_tests_properties(${name} PROPERTIES ${ARGN})
  endif()
endfunction()
bipedevo_python_test(gait_metrics gait LABELS unit)
bipedevo_python_test(lasting_tool lasting LABELS unit)
bipedevo_python_test(study_files study_files LABELS unit)
bipedevo_python_test(champion_tool champion LABELS unit)
bipedevo_python_test(archive_tool archive LABELS unit)
bipedevo_python_test(results_tool results LABELS unit)
bipedevo_python_test(plot_tool plot LABELS unit)
bipedevo_python_test(screen_tool screen LABELS unit)
# The screen's page against its committed runs (bipedevo screen report --check).
add_test(NAME screen_page COMMAND ${BIPEDEVO_VENV}/bin/bipedevo screen report --check)
set_tests_properties(screen_page PROPERTIES LABELS unit)
# The controller kinds' page against its committed runs (bipedevo kinds report --check).
add_test(NAME kinds_page COMMAND ${BIPEDEVO_VENV}/bin/bipedevo kinds report --check)
set_tests_properties(kinds_page PROPERTIES LABELS unit)
# The islands comparison's page against its committed runs (bipedevo islands report --check).
add_test(NAME islands_page COMMAND ${BIPEDEVO_VENV}/bin/bipedevo islands report --check)
set_tests_properties(islands_page PROPERTIES LABELS unit)
# The results page, README, REPRODUCTION.md and the dated notes' blocks agree with the data
# (bipedevo results --check).
add_test(NAME results_page COMMAND ${BIPEDEVO_VENV}/bin/bipedevo results --check)
set_tests_properties(results_page PROPERTIES LABELS unit)
# The quadruped study's page against its committed runs (needs the worker).
bipedevo_python_test(quadruped_study quadruped)
# Every committed genome re-evaluated (needs the worker), and real walkers under criterion v2.
bipedevo_python_test(committed_genomes committed_genomes)
# The clearance-by-bars page against its data, and a committed walker over the bars again (needs the worker).
bipedevo_python_test(bars_study bars)
# Every elite of every committed map of gaits re-evaluated.
bipedevo_python_test(committed_maps maps)

# Helpers of the end-to-end tests: a hostile peer, and the fuzzer's seed corpus.
add_executable(bipedevo-rogue-peer e2e/rogue_peer.cpp)
target_link_libraries(bipedevo-rogue-peer PRIVATE bipedevo::sim bipedevo::net)
add_executable(bipedevo-fuzz-seeds fuzz/seeds_main.cpp)
target_link_libraries(bipedevo-fuzz-seeds PRIVATE bipedevo::sim bipedevo::net)

# A test script that starts the real programs: bash SCRIPT MASTER WORKER STATUS ROGUE.
function(bipedevo_script_test name script label timeout)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:bipedevo-master>
            $<TARGET_FILE:bipedevo-worker> $<TARGET_FILE:bipedevo-status> $<TARGET_FILE:bipedevo-rogue-peer>)
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} ${ARGN})
endfunction()

# End to end: the service, bad input, a short experiment, CURVE, hostile peers, the evaluation
# service's Python clients, a study run by bipedevo lasting --run, the Python package installed
# into a fresh venv.
bipedevo_script_test(service_e2e e2e/service_test.sh e2e 600)
bipedevo_script_test(islands_e2e e2e/islands_test.sh e2e 300)
bipedevo_script_test(map_elites_e2e e2e/map_elites_test.sh e2e 300)
bipedevo_script_test(cmaes_e2e e2e/cmaes_test.sh e2e 300)
bipedevo_script_test(task_e2e e2e/task_test.sh e2e 300)
bipedevo_script_test(body_e2e e2e/body_test.sh e2e 300)
bipedevo_script_test(cli_e2e e2e/cli_test.sh e2e 300)
bipedevo_script_test(experiment_e2e e2e/experiment_test.sh e2e 600)
bipedevo_script_test(curve_e2e e2e/curve_test.sh e2e 300)
bipedevo_script_test(hostile_e2e e2e/hostile_test.sh e2e 300)
bipedevo_script_test(throughput_e2e e2e/throughput_test.sh e2e 600)
bipedevo_script_test(metrics_e2e e2e/metrics_test.sh e2e 300)
bipedevo_script_test(client_service_e2e e2e/client_service_test.sh e2e 300)
bipedevo_script_test(lasting_run_e2e e2e/lasting_run_test.sh e2e 300)
bipedevo_script_test(python_package e2e/python_package_test.sh e2e 300)
# The Debian package (CPack) installed by apt into a clean debootstrapped Debian root, run from PATH.
bipedevo_script_test(deb_package e2e/deb_test.sh e2e 900)

# In a real browser (Debian's Chromium through playwright-core): the replay file and the video.
bipedevo_script_test(replay_browser browser/replay_test.sh e2e 600)
bipedevo_script_test(dashboard_browser browser/dashboard_test.sh e2e 600)
bipedevo_script_test(dashboard_runs_browser browser/dashboard_runs_test.sh e2e 600)

# Cluster: a real single-node Slurm, a real 3-node Slurm in namespaces, a multi-host run in
# network namespaces (root), and the
# Kubernetes manifests validated offline.
bipedevo_script_test(slurm_cluster cluster/slurm_test.sh cluster 600 RUN_SERIAL TRUE)
bipedevo_script_test(multihost_netns cluster/multihost_test.sh cluster 600 RUN_SERIAL TRUE)
bipedevo_script_test(slurm_nodes cluster/slurm_nodes_test.sh cluster 900 RUN_SERIAL TRUE)
add_test(NAME k8s_manifests COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/k8s/validate.sh)
set_tests_properties(k8s_manifests PROPERTIES LABELS cluster TIMEOUT 600)

# libFuzzer on the message handling, for a bounded time (tests/fuzz/run.sh builds it with clang).
add_test(NAME fuzz_messages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh)
set_tests_properties(fuzz_messages PROPERTIES LABELS fuzz TIMEOUT 900 ENVIRONMENT "FUZZ_SECONDS=60")
