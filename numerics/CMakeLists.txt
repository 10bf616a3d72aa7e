# numerics: RAII wrappers around SUNDIALS (CVODE) shared by the arm dynamics, the receiver
# circuit and the kernel's continuous models.
file(GLOB numerics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(numerics SOURCES ${numerics_sources}
  PUBLIC_DEPS skinsim::core
  PRIVATE_DEPS ${SKINSIM_SUNDIALS_LIBS})
