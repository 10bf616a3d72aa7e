# The `skinsim` executable: main.cpp plus one cmd_*.cpp per subcommand (self-registering).
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(skinsim ${app_sources})
target_link_libraries(skinsim PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  skinsim::core skinsim::models skinsim::hardware_models skinsim::controller skinsim::scenario
  skinsim::traces skinsim::worlds skinsim::kernel skinsim::cosim skinsim::timing skinsim::sweep)
target_compile_definitions(skinsim PRIVATE SKINSIM_VERSION="${PROJECT_VERSION}")
install(TARGETS skinsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
