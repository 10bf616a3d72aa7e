# simulation: skinsim::Simulation, a co-simulation run as a library object (build from a
# scenario, step, probe, change, finish with the summary, traces and plots of `skinsim
# run`; docs/python.md), and the receiver calibration check that `run` and `validate` share.
file(GLOB simulation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(simulation SOURCES ${simulation_sources}
  PUBLIC_DEPS skinsim::core skinsim::scenario skinsim::cosim skinsim::report skinsim::timing
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS skinsim::traces skinsim::hardware_models yaml-cpp)
