# traces: run outputs (CSV signal traces, event trace, VCD, JSON summary, SHA-256),
# atomic output folders, trace comparison and gnuplot batch plots. Depends on core only.
file(GLOB traces_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
skinsim_library(traces SOURCES ${traces_sources}
  PUBLIC_DEPS skinsim::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS OpenSSL::Crypto fmt::fmt yaml-cpp ZLIB::ZLIB PkgConfig::LIBDEFLATE)
