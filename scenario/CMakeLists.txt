# scenario: YAML scenario files. One visit() per parameter struct (src/keys_*.cpp) drives
# loading with FILE:LINE:COL diagnostics, printing the effective configuration, and --set.
file(GLOB scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(scenario SOURCES ${scenario_sources}
  PUBLIC_DEPS skinsim::core skinsim::models skinsim::hardware_models skinsim::controller
  PRIVATE_DEPS yaml-cpp OpenSSL::Crypto)
