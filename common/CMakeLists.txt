# The model, the evaluation and what both programs share; knows neither the GA nor the network.
add_library(bipedevo_common STATIC
  biped_model.cpp
  biped_world.cpp
  cli.cpp
  curve.cpp
  evaluation.cpp
  genome.cpp
  json_file.cpp
  logging.cpp
  model_config.cpp
  model_options.cpp
  open_loop.cpp
  ode_handle.cpp
  rhythm_generator.cpp
  trace_csv.cpp
  wire_codec.cpp)
add_library(bipedevo::common ALIAS bipedevo_common)
target_include_directories(bipedevo_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bipedevo_common
  PUBLIC PkgConfig::ODE Eigen3::Eigen spdlog::spdlog nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads cppzmq
  PRIVATE bipedevo_warnings
  PUBLIC bipedevo::proto)
