skinsim_bench(kernel_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/kernel_bench.cpp LIBS skinsim::kernel)
skinsim_bench(cosim_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cosim_bench.cpp
  LIBS skinsim::cosim skinsim::scenario skinsim::traces)
