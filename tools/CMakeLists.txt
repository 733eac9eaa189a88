# The open-loop patterns (can the body walk at all without a network?): the search tool and tests.
add_library(bipedevo_open_loop STATIC open_loop.cpp)
add_library(bipedevo::open_loop ALIAS bipedevo_open_loop)
target_link_libraries(bipedevo_open_loop PUBLIC bipedevo::sim PRIVATE bipedevo_warnings)

# A progress reply as JSON (bipedevo-status --json, the dashboard).
add_library(bipedevo_progress_json STATIC progress_json.cpp)
target_include_directories(bipedevo_progress_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bipedevo_progress_json PUBLIC bipedevo::net PRIVATE bipedevo_warnings)

add_executable(bipedevo-status status_main.cpp)
target_link_libraries(bipedevo-status PRIVATE bipedevo_progress_json CLI11::CLI11 bipedevo_warnings)

add_executable(bipedevo-open-loop-search open_loop_search.cpp)
target_link_libraries(bipedevo-open-loop-search PRIVATE bipedevo::open_loop bipedevo::cli bipedevo_warnings)

add_executable(bipedevo-robustness robustness_main.cpp)
target_link_libraries(bipedevo-robustness PRIVATE bipedevo::cli bipedevo_warnings)

add_executable(bipedevo-keygen keygen_main.cpp)
target_link_libraries(bipedevo-keygen PRIVATE bipedevo::net CLI11::CLI11 bipedevo_warnings)

