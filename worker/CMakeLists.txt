# What bipedevo-worker needs without the network: its command line, --eval and --describe.
add_library(bipedevo_worker_cli STATIC video.cpp worker_config.cpp worker_main.cpp)
add_library(bipedevo::worker_cli ALIAS bipedevo_worker_cli)
target_include_directories(bipedevo_worker_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(bipedevo_worker_cli PRIVATE BIPEDEVO_VIEWER_DIR="${PROJECT_SOURCE_DIR}/viewer")
target_link_libraries(bipedevo_worker_cli PUBLIC bipedevo::sim bipedevo::replay bipedevo::cli PRIVATE bipedevo_warnings)

# The worker loop (DEALER, heartbeats, reconnection) over the simulation core's evaluation.
add_library(bipedevo_worker STATIC evaluation_pool.cpp master_connection.cpp null_worker.cpp request_validation.cpp
  worker_loop.cpp)
add_library(bipedevo::worker ALIAS bipedevo_worker)
target_link_libraries(bipedevo_worker PUBLIC bipedevo::worker_cli bipedevo::sim bipedevo::net PRIVATE bipedevo_warnings)
target_compile_definitions(bipedevo_worker PRIVATE BIPEDEVO_VERSION="${PROJECT_VERSION}")

# bipedevo-worker: --eval and --describe in this process; serving becomes bipedevo-worker-serve.
add_executable(bipedevo-worker main.cpp)
target_link_libraries(bipedevo-worker PRIVATE bipedevo::worker_cli)
add_executable(bipedevo-worker-serve serve_main.cpp)
target_link_libraries(bipedevo-worker-serve PRIVATE bipedevo::worker)
add_dependencies(bipedevo-worker bipedevo-worker-serve)
bipedevo_forbid_links(bipedevo-worker "zmq" "proto" "bipedevo_net" "bipedevo_worker$")
