# The `skinsim` executable: main.cpp over the command line of cli.cpp and one cmd_*.cpp per
# subcommand (self-registering, so an object library: a static one would drop them).
# fuzz/cli_fuzz links the same objects.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(skinsim_cli OBJECT ${cli_sources})
target_include_directories(skinsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set(skinsim_app_libs CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
foreach(lib core numerics models hardware_models controller scenario checks traces worlds kernel
    cosim timing report simulation sweep)
  list(APPEND skinsim_app_libs skinsim::${lib})
endforeach()
target_link_libraries(skinsim_cli PUBLIC ${skinsim_app_libs} PRIVATE yaml-cpp)
target_compile_definitions(skinsim_cli PRIVATE SKINSIM_VERSION="${PROJECT_VERSION}")
add_executable(skinsim main.cpp)
target_link_libraries(skinsim PRIVATE skinsim_cli)
install(TARGETS skinsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
