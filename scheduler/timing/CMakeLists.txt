# timing: the timing model (constraints over the scenario's periods and costs), its
# analysis and its verification by co-simulation (docs/timing.md).
file(GLOB timing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(timing SOURCES ${timing_sources}
  PUBLIC_DEPS skinsim::core skinsim::scenario skinsim::hardware_models skinsim::traces skinsim::checks
  PRIVATE_DEPS skinsim::cosim skinsim::models skinsim::controller)
