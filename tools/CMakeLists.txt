add_executable(bipedevo-status status_main.cpp)
target_link_libraries(bipedevo-status PRIVATE bipedevo::common cppzmq bipedevo_warnings)

add_executable(bipedevo-open-loop-search open_loop_search.cpp)
target_link_libraries(bipedevo-open-loop-search PRIVATE bipedevo::common bipedevo_warnings)

add_executable(bipedevo-robustness robustness_main.cpp)
target_link_libraries(bipedevo-robustness PRIVATE bipedevo::common bipedevo_warnings)

add_executable(bipedevo-keygen keygen_main.cpp)
target_link_libraries(bipedevo-keygen PRIVATE bipedevo::common bipedevo_warnings)
