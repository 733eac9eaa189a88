cmake_minimum_required(VERSION 3.25)
project(bipedevo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(BIPEDEVO_BUILD_TESTS "Build the tests" ON)
option(BIPEDEVO_BUILD_BENCH "Build the benchmarks" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(cppzmq REQUIRED)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# Warnings on and clean, for our own targets only (generated protobuf code is exempt).
add_library(bipedevo_warnings INTERFACE)
target_compile_options(bipedevo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wno-missing-field-initializers -Werror=return-type)

# The page scripts (viewer/, dashboard/page/) are bundled by esbuild from node_modules/ (`npm ci`).
set(BIPEDEVO_ESBUILD ${PROJECT_SOURCE_DIR}/node_modules/.bin/esbuild)
if(NOT EXISTS ${BIPEDEVO_ESBUILD})
  message(FATAL_ERROR "esbuild not found in node_modules/: run `npm ci` in ${PROJECT_SOURCE_DIR} (tools/build.sh does)")
endif()

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(master)
add_subdirectory(worker)
add_subdirectory(tools)
add_subdirectory(dashboard)
add_subdirectory(python)

if(BIPEDEVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIPEDEVO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Install (GNUInstallDirs): the programs, the viewer's bundled script, the wire contract and the
# committed bodies; `cmake --install build`, or a Debian package: `cpack --config build/CPackConfig.cmake`.
# The programs are also one target, `programs`: what the main job builds (tools/build.sh --main).
set(BIPEDEVO_PROGRAMS bipedevo-master bipedevo-worker bipedevo-worker-serve bipedevo-status bipedevo-dashboard
    bipedevo-robustness bipedevo-keygen bipedevo-open-loop-search)
add_custom_target(programs)
add_dependencies(programs ${BIPEDEVO_PROGRAMS})
include(GNUInstallDirs)
install(TARGETS ${BIPEDEVO_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_BINARY_DIR}/viewer/replay.js DESTINATION ${CMAKE_INSTALL_DATADIR}/bipedevo/viewer)
install(FILES proto/bipedevo/v2/bipedevo.proto proto/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/bipedevo/proto)
install(DIRECTORY docs/bodies/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bipedevo/bodies)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Debian package: its runtime libraries found by dpkg-shlibdeps from the binaries themselves,
# what only some commands use (--video, the study tools) suggested.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME bipedevo)
set(CPACK_PACKAGE_VENDOR "The bipedevo authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "distributed evolution of biped walking (C. Paul's bilateral decoupling), master and workers over ZeroMQ")
set(CPACK_PACKAGE_CONTACT "The bipedevo authors <bipedevo@localhost>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "chromium, ffmpeg, python3-matplotlib, python3-numpy, python3-zmq, python3-protobuf")
include(CPack)
