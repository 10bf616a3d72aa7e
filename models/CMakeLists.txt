# models: arm kinematics and dynamics, the PUMA servo, world and contact geometry on ODE.
file(GLOB models_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(models SOURCES ${models_sources}
  PUBLIC_DEPS skinsim::core skinsim::numerics Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::ODE Threads::Threads)
# The four-lane ray kernels take square roots only of non-negative sums: without errno the
# compiler emits bare (correctly rounded, so identical) square-root instructions.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/world_ray_bundle.cpp
  PROPERTIES COMPILE_OPTIONS -fno-math-errno)
