# libFuzzer targets (clang only; configure with -DSKINSIM_FUZZ=ON, CC=clang CXX=clang++).
# In such a build every library is compiled with coverage, ASan and UBSan (the root
# CMakeLists.txt), so the fuzzers see into the models, not only the code they compile.
# scenario_fuzz compiles the scenario loader's sources itself, instrumented; it links the
# models and hardware_models libraries (not instrumented) for the loader's pose checks
# against the world and its check that the planner's arm reaches every sensor of the layout.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SKINSIM_FUZZ needs clang (CC=clang CXX=clang++)")
endif()
file(GLOB fuzz_scenario_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenario/src/*.cpp)
add_executable(scenario_fuzz scenario_fuzz.cpp ${fuzz_scenario_sources})
target_include_directories(scenario_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/scenario/include ${PROJECT_SOURCE_DIR}/core/include
  ${PROJECT_SOURCE_DIR}/models/include ${PROJECT_SOURCE_DIR}/hardware_models/include
  ${PROJECT_SOURCE_DIR}/controller/include)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(scenario_fuzz PRIVATE yaml-cpp OpenSSL::Crypto Eigen3::Eigen skinsim::hardware_models
  skinsim::models)

# cli_fuzz: the whole command line in-process (cli_harness.h), over the objects of apps/.
add_executable(cli_fuzz cli_fuzz.cpp)
target_compile_definitions(cli_fuzz PRIVATE SKINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(cli_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(cli_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(cli_fuzz PRIVATE skinsim_cli)
