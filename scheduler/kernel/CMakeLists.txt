# kernel: the discrete-event kernel; needs only core.
file(GLOB kernel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(kernel SOURCES ${kernel_sources}
  PUBLIC_DEPS skinsim::core
  PRIVATE_DEPS Threads::Threads)
