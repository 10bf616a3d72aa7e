# report: what a finished co-simulation run leaves besides its traces: summary.json, the
# check of the scenario's expect block, and the plots drawn from the traces (docs/cosim.md).
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(report SOURCES ${report_sources}
  PUBLIC_DEPS skinsim::core skinsim::scenario skinsim::cosim nlohmann_json::nlohmann_json
  PRIVATE_DEPS skinsim::models skinsim::hardware_models skinsim::traces)
target_compile_definitions(skinsim_report PRIVATE SKINSIM_VERSION="${PROJECT_VERSION}")
