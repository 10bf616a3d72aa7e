# cosim: one co-simulation run on the kernel (cosim.h; docs/cosim.md).
file(GLOB cosim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(cosim SOURCES ${cosim_sources}
  PUBLIC_DEPS skinsim::core skinsim::kernel skinsim::scenario skinsim::hardware_models
  PRIVATE_DEPS skinsim::models skinsim::controller skinsim::traces)
