# hardware_models: skin layout, optics of the sensor pairs, module electronics (circuit and
# envelope receivers), sensor interface with mux and ADC, 68020/68881 cost model.
file(GLOB hw_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(hardware_models SOURCES ${hw_sources}
  PUBLIC_DEPS skinsim::core skinsim::numerics skinsim::models Eigen3::Eigen)
# The optics take square roots only of non-negative values (norms, 1 - c^2 clamped): without
# errno the compiler emits bare (correctly rounded, so identical) square-root instructions.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/optics.cpp
  PROPERTIES COMPILE_OPTIONS -fno-math-errno)
