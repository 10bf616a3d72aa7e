cmake_minimum_required(VERSION 3.25)
project(skinsim VERSION 0.1.0 LANGUAGES C CXX)

# skinsim: deterministic co-simulation of the Cheung & Lumelsky (1989) sensor-skin arm.
# One library target per code folder; dependencies point one way:
#   core <- models <- hardware_models      controller <- core only
#   scenario <- {models, hardware_models, controller}
#   traces <- core      worlds <- {models, scenario, traces}
#   kernel <- core      cosim <- {kernel, scenario, models, hardware_models, controller, traces}
#   timing <- cosim      report <- cosim      simulation <- {cosim, timing, report}
#   sweep <- {cosim, timing, worlds}      apps <- everything      python <- simulation, sweep

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SKINSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SKINSIM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SKINSIM_BUILD_TESTS "Build the tests" ON)
option(SKINSIM_BUILD_BENCH "Build the benchmarks" ON)

# Designated initialisers that leave members at their defaults are intended, not missing.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(SKINSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SKINSIM_FUZZ)  # coverage for libFuzzer and both sanitizers in every library (fuzz/)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(cmake/sundials.cmake)  # SKINSIM_SUNDIALS_LIBS: the optimised build, else the system one
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)
# Compressed traces: libdeflate compresses (about 3x zlib's speed at its ratio), zlib reads.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(Threads REQUIRED)
# The Python package (python/, docs/python.md). Debian's pybind11 and numpy belong to
# /usr/bin/python3, while the `python3` on PATH may be another interpreter (pyenv): that one
# unless Python3_EXECUTABLE says otherwise; the Python tests run it too.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the skinsim package")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

# skinsim_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates skinsim_NAME with alias skinsim::NAME and include/ as its public headers.
function(skinsim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(skinsim_${name} STATIC ${ARG_SOURCES})
  add_library(skinsim::${name} ALIAS skinsim_${name})
  set_target_properties(skinsim_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(skinsim_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(skinsim_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  install(TARGETS skinsim_${name} EXPORT skinsimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# skinsim_test_folder(LIBS ...): every *_test.cpp in the folder becomes one executable
# <folder>_tests; every *_long_test.cpp becomes <folder>_long_tests with the label "long"
# (excluded from the default suite).
function(skinsim_test_folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  file(GLOB all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  file(GLOB long CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_long_test.cpp)
  if(long)
    list(REMOVE_ITEM all ${long})
    skinsim_test(${folder}_long_tests SOURCES ${long} LIBS ${ARG_LIBS} LABELS long)
  endif()
  if(all)
    skinsim_test(${folder}_tests SOURCES ${all} LIBS ${ARG_LIBS})
  endif()
endfunction()

# skinsim_test(NAME SOURCES ... LIBS ... [LABELS ...])
# One GoogleTest executable registered with CTest (tests discovered one by one).
if(SKINSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
function(skinsim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SKINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKINSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Code folders, in dependency order; tests/ and bench/ mirror them.
foreach(dir core numerics models hardware_models controller scenario checks traces worlds scheduler
            report simulation sweep apps python)
  add_subdirectory(${dir})
endforeach()
if(SKINSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SKINSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SKINSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installed package: find_package(skinsim) gives skinsim::core, skinsim::models, ...
include(CMakePackageConfigHelpers)
install(EXPORT skinsimTargets NAMESPACE skinsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinsim)
configure_package_config_file(cmake/skinsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/skinsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/skinsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skinsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/skinsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinsim)
