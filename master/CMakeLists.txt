# The GA, the evaluators (in-process threads, ZeroMQ dispatcher), checkpoints, progress.
add_library(bipedevo_master STATIC
  evaluator.cpp
  evaluation_service.cpp
  metrics.cpp
  lease_book.cpp
  owner_turns.cpp
  verifier.cpp
  worker_table.cpp
  writer_thread.cpp
  algorithm.cpp
  algorithms.cpp
  evolution.cpp
  fitness_cache.cpp
  ga.cpp
  archive.cpp
  cmaes.cpp
  islands.cpp
  island_pool.cpp
  map_elites.cpp
  map_elites_config.cpp
  search_settings.cpp
  local_evaluator.cpp
  master_config.cpp
  master_main.cpp
  progress.cpp
  run_folder.cpp
  random.cpp
  result_validation.cpp
  run_state.cpp
  status_server.cpp
  zmq_dispatcher.cpp)
add_library(bipedevo::master ALIAS bipedevo_master)
find_package(prometheus-cpp CONFIG REQUIRED)
target_link_libraries(bipedevo_master PUBLIC bipedevo::sim bipedevo::net bipedevo::cli PRIVATE prometheus-cpp::pull
  bipedevo_warnings)

add_executable(bipedevo-master main.cpp)
target_link_libraries(bipedevo-master PRIVATE bipedevo::master)
