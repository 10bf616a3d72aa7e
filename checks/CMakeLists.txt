# checks: consistency checks of a scenario (docs/verification.md): the poll table, the
# skin's dead zones, the modules' VCO rates against the light between them, the ADC's LSB
# and the planner's assumed arm. Reads parameters only; runs no co-simulation.
file(GLOB checks_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(checks SOURCES ${checks_sources}
  PUBLIC_DEPS skinsim::core skinsim::scenario
  PRIVATE_DEPS skinsim::hardware_models skinsim::controller skinsim::models)
