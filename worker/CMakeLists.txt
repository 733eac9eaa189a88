# The worker loop (DEALER, heartbeats, reconnection) over common's evaluation.
add_library(bipedevo_worker STATIC evaluation_pool.cpp master_connection.cpp null_worker.cpp request_validation.cpp
  worker_loop.cpp worker_main.cpp)
add_library(bipedevo::worker ALIAS bipedevo_worker)
target_link_libraries(bipedevo_worker PUBLIC bipedevo::sim bipedevo::net bipedevo::cli PRIVATE bipedevo_warnings)
target_compile_definitions(bipedevo_worker PRIVATE BIPEDEVO_VERSION="${PROJECT_VERSION}")

add_executable(bipedevo-worker main.cpp)
target_link_libraries(bipedevo-worker PRIVATE bipedevo::worker)
