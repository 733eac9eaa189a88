add_executable(bipedevo-status status_main.cpp)
target_link_libraries(bipedevo-status PRIVATE bipedevo::common cppzmq bipedevo_warnings)
