# report: what a finished co-simulation run leaves besides its traces: summary.json, the
# check of the scenario's expect block, the plots drawn from the traces (docs/cosim.md) and
# the run viewer, viewer.html (docs/viewer.md).
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The viewer's page and script (viewer/), embedded into a generated source at build time.
set(viewer_assets ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(OUTPUT ${viewer_assets}
  COMMAND ${CMAKE_COMMAND} -DHTML=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.html
    -DJS=${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js -DOUT=${viewer_assets}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS viewer/viewer.html viewer/viewer.js viewer/embed.cmake
  COMMENT "Embedding the run viewer page")
skinsim_library(report SOURCES ${report_sources} ${viewer_assets}
  PUBLIC_DEPS skinsim::core skinsim::scenario skinsim::cosim nlohmann_json::nlohmann_json
  PRIVATE_DEPS skinsim::models skinsim::hardware_models skinsim::traces ZLIB::ZLIB)
target_include_directories(skinsim_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(skinsim_report PRIVATE SKINSIM_VERSION="${PROJECT_VERSION}")
