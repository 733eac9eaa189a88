# The live dashboard: the status socket's client, an HTTP server (cpp-httplib) and its page
# (page/, bundled with uPlot and the replay's viewer by esbuild, embedded in the program).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB BIPEDEVO_DASHBOARD_PAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/* ${PROJECT_SOURCE_DIR}/viewer/src/*)
set(page_out ${CMAKE_CURRENT_BINARY_DIR}/page)
add_custom_command(OUTPUT ${page_out}/dashboard.js
  COMMAND ${BIPEDEVO_ESBUILD} ${CMAKE_CURRENT_SOURCE_DIR}/page/dashboard_main.js --bundle --minify --format=iife
    --loader:.css=text --log-level=warning --outfile=${page_out}/dashboard.js
  DEPENDS ${BIPEDEVO_DASHBOARD_PAGE} ${PROJECT_SOURCE_DIR}/package-lock.json
  COMMENT "Bundling dashboard/page/dashboard_main.js")
add_custom_command(OUTPUT ${page_out}/dashboard_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${page_out}/dashboard_assets.cpp -DNAMES=kDashboardScript -DFILES=${page_out}/dashboard.js
    -DNAMESPACE=dashboard_assets -P ${PROJECT_SOURCE_DIR}/common/replay/embed.cmake
  DEPENDS ${page_out}/dashboard.js ${PROJECT_SOURCE_DIR}/common/replay/embed.cmake)

# The runs browser's files and paths (run_browser.h), apart for its unit tests.
add_library(bipedevo_run_browser STATIC run_browser.cpp)
target_include_directories(bipedevo_run_browser PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bipedevo_run_browser PUBLIC bipedevo::util nlohmann_json::nlohmann_json PRIVATE bipedevo_warnings)

add_executable(bipedevo-dashboard dashboard_main.cpp dashboard.cpp ${page_out}/dashboard_assets.cpp)
target_include_directories(bipedevo-dashboard PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bipedevo-dashboard PRIVATE bipedevo_run_browser bipedevo_progress_json bipedevo::replay bipedevo::cli PkgConfig::HTTPLIB
  bipedevo_warnings)
