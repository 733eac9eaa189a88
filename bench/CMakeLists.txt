add_executable(bipedevo_bench simulation_bench.cpp)
target_link_libraries(bipedevo_bench PRIVATE bipedevo::sim benchmark::benchmark bipedevo_warnings)
target_compile_definitions(bipedevo_bench PRIVATE BIPEDEVO_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
