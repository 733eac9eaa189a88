# common/ is four libraries; the arrows point down only (net and cli stand on sim and util,
# sim on util), and the build enforces it: the simulation core links no network library.

# util: logging, digests, JSON files.
add_library(bipedevo_util STATIC util/json_file.cpp util/logging.cpp)
add_library(bipedevo::util ALIAS bipedevo_util)
target_include_directories(bipedevo_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bipedevo_util PUBLIC spdlog::spdlog nlohmann_json::nlohmann_json PRIVATE bipedevo_warnings)

# sim: the model, the genome, the rhythm generators, the biped in ODE, the evaluation, the trace.
# Knows neither the GA nor the network.
add_library(bipedevo_sim STATIC
  sim/biped_model.cpp
  sim/biped_world.cpp
  sim/body_plan.cpp
  sim/evaluation.cpp
  sim/gait_descriptors.cpp
  sim/genome.cpp
  sim/genome_description.cpp
  sim/model_config.cpp
  sim/ode_handle.cpp
  sim/controllers.cpp
  sim/ground.cpp
  sim/matsuoka.cpp
  sim/rhythm_generator.cpp
  sim/trace_csv.cpp
  sim/urdf_body.cpp
  sim/urdf_frames.cpp)
add_library(bipedevo::sim ALIAS bipedevo_sim)
target_link_libraries(bipedevo_sim PUBLIC bipedevo::util PkgConfig::ODE PkgConfig::URDFDOM Eigen3::Eigen Threads::Threads
  PRIVATE bipedevo_warnings)

# net: the one codec of the wire contract, CURVE, polling.
add_library(bipedevo_net STATIC net/curve.cpp net/wire_codec.cpp)
add_library(bipedevo::net ALIAS bipedevo_net)
target_link_libraries(bipedevo_net PUBLIC bipedevo::util cppzmq PRIVATE bipedevo::proto bipedevo_warnings)

# cli: what the programs' command lines share (parsed options, the model's flags, stop signals).
add_library(bipedevo_cli STATIC cli/cli.cpp cli/model_options.cpp)
add_library(bipedevo::cli ALIAS bipedevo_cli)
target_link_libraries(bipedevo_cli PUBLIC bipedevo::sim CLI11::CLI11 PRIVATE bipedevo_warnings)

# The dependency rule, checked at configure time: no network (or CLI) library in sim's closure.
function(bipedevo_forbid_links target)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    if(TARGET ${current})
      get_target_property(aliased ${current} ALIASED_TARGET)
      if(aliased)
        list(APPEND todo ${aliased})
        continue()
      endif()
      get_target_property(links ${current} LINK_LIBRARIES)
      get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
      foreach(link IN LISTS links interface)
        if(link AND NOT link MATCHES "^\\$<")
          list(APPEND todo ${link})
        endif()
      endforeach()
    endif()
  endwhile()
  foreach(forbidden IN LISTS ARGN)
    foreach(dep IN LISTS seen)
      if(dep MATCHES "${forbidden}")
        message(FATAL_ERROR "${target} must not link ${dep}: the simulation core knows no network")
      endif()
    endforeach()
  endforeach()
endfunction()
bipedevo_forbid_links(bipedevo_sim "zmq" "proto" "CLI11" "bipedevo_net" "bipedevo_cli" "bipedevo_master"
  "bipedevo_worker")

# replay: the 3D replay's payload and its self-contained HTML page, with the viewer's scripts
# (viewer/, bundled with three.js and uPlot by esbuild from node_modules/, `npm ci`) embedded.
file(GLOB BIPEDEVO_VIEWER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/src/*)
set(viewer_out ${PROJECT_BINARY_DIR}/viewer)
foreach(bundle replay)
  add_custom_command(OUTPUT ${viewer_out}/${bundle}.js
    COMMAND ${BIPEDEVO_ESBUILD} ${PROJECT_SOURCE_DIR}/viewer/src/${bundle}_main.js --bundle --minify --format=iife
      --loader:.css=text --log-level=warning --outfile=${viewer_out}/${bundle}.js
    DEPENDS ${BIPEDEVO_VIEWER_SOURCES} ${PROJECT_SOURCE_DIR}/package-lock.json
    COMMENT "Bundling viewer/src/${bundle}_main.js")
endforeach()
add_custom_command(OUTPUT ${viewer_out}/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${viewer_out}/viewer_assets.cpp -DNAMES=kReplayScript -DFILES=${viewer_out}/replay.js
    -DNAMESPACE=viewer_assets -P ${CMAKE_CURRENT_SOURCE_DIR}/replay/embed.cmake
  DEPENDS ${viewer_out}/replay.js ${CMAKE_CURRENT_SOURCE_DIR}/replay/embed.cmake)
add_library(bipedevo_replay STATIC replay/replay_file.cpp ${viewer_out}/viewer_assets.cpp)
add_library(bipedevo::replay ALIAS bipedevo_replay)
target_link_libraries(bipedevo_replay PUBLIC bipedevo::sim PRIVATE bipedevo_warnings)
