# SUNDIALS: the optimised build that tools/build_sundials.sh makes from Debian's source
# package (static, -O2) when there is one, else the system libsundials-dev (compiled by
# Debian without optimisation: CVODE's vector and matrix loops then cost several times
# more). Sets SKINSIM_SUNDIALS_LIBS, the targets skinsim's numerics link.
set(SKINSIM_SUNDIALS_ROOT "" CACHE STRING
  "Prefix of the optimised SUNDIALS (tools/build_sundials.sh); required when set. Empty: \
${PROJECT_SOURCE_DIR}/build/_deps/sundials if it exists, else the system SUNDIALS; \
'system': the system SUNDIALS")

set(_sundials_root "${SKINSIM_SUNDIALS_ROOT}")
if(_sundials_root STREQUAL "system")  # on purpose (to compare): no optimised build looked for
  set(_sundials_root "${PROJECT_BINARY_DIR}/no-optimised-sundials")
  set(_sundials_wanted FALSE)
else()
  set(_sundials_wanted TRUE)
  if(_sundials_root)  # a relative prefix is taken from the source tree, as setup.sh's is
    get_filename_component(_sundials_root "${_sundials_root}" ABSOLUTE BASE_DIR "${PROJECT_SOURCE_DIR}")
  endif()
endif()
if(NOT _sundials_root)
  set(_sundials_root "${PROJECT_SOURCE_DIR}/build/_deps/sundials")
endif()
set(_sundials_stamp "${_sundials_root}/skinsim-sundials-version")
# The system package's version: the optimised build must be of the very same sources.
execute_process(COMMAND dpkg-query -W -f=\${Version} libsundials-dev
  OUTPUT_VARIABLE _sundials_system RESULT_VARIABLE _sundials_dpkg ERROR_QUIET)
if(NOT _sundials_dpkg EQUAL 0)
  set(_sundials_system "")
endif()

if(EXISTS "${_sundials_stamp}")
  file(READ "${_sundials_stamp}" _sundials_built)
  string(STRIP "${_sundials_built}" _sundials_built)
  if(_sundials_system AND NOT _sundials_built STREQUAL _sundials_system)
    message(FATAL_ERROR "${_sundials_root} holds SUNDIALS ${_sundials_built}, the system's "
      "libsundials-dev is ${_sundials_system}: run tools/build_sundials.sh ${_sundials_root}")
  endif()
  # A SUNDIALS_DIR cached by an earlier configure (the system's) would win over PATHS.
  if(NOT SUNDIALS_DIR STREQUAL "${_sundials_root}/lib/cmake/sundials")
    unset(SUNDIALS_DIR CACHE)
  endif()
  find_package(SUNDIALS REQUIRED CONFIG PATHS "${_sundials_root}" NO_DEFAULT_PATH)
  # Debian's version is [epoch:]upstream[+dfsgN]-revision; SUNDIALS' own is the upstream part.
  string(REGEX REPLACE "^([0-9]+:)?([0-9.]+).*$" "\\2" _sundials_upstream "${_sundials_built}")
  if(NOT SUNDIALS_VERSION VERSION_EQUAL _sundials_upstream)
    message(FATAL_ERROR "${_sundials_root}: SUNDIALS ${SUNDIALS_VERSION} installed, "
      "${_sundials_built} recorded: run tools/build_sundials.sh ${_sundials_root}")
  endif()
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: optimised build of ${_sundials_built} in "
    "${_sundials_root}")
  set(_sundials_kind static)
  set(SKINSIM_SUNDIALS_HINT "${_sundials_root}")
elseif(SKINSIM_SUNDIALS_ROOT AND _sundials_wanted)
  message(FATAL_ERROR "SKINSIM_SUNDIALS_ROOT=${SKINSIM_SUNDIALS_ROOT} holds no SUNDIALS build "
    "(no skinsim-sundials-version): run tools/build_sundials.sh ${SKINSIM_SUNDIALS_ROOT}")
else()
  if(SUNDIALS_DIR AND EXISTS "${SUNDIALS_DIR}/../../../skinsim-sundials-version")
    unset(SUNDIALS_DIR CACHE)  # an optimised build cached by an earlier configure
  endif()
  find_package(SUNDIALS 6 REQUIRED)
  if(_sundials_wanted)
    message(WARNING "SUNDIALS ${SUNDIALS_VERSION}: the system's (Debian compiles it without "
      "optimisation: the circuit receiver and the CVODE arm run 2.5x slower, docs/performance.md). "
      "tools/setup.sh builds the optimised one into ${_sundials_root}.")
  else()
    message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: the system's (SKINSIM_SUNDIALS_ROOT=system)")
  endif()
  set(_sundials_kind shared)
  set(SKINSIM_SUNDIALS_HINT "")
endif()

set(SKINSIM_SUNDIALS_LIBS
  SUNDIALS::cvode_${_sundials_kind} SUNDIALS::nvecserial_${_sundials_kind}
  SUNDIALS::sunmatrixdense_${_sundials_kind} SUNDIALS::sunlinsoldense_${_sundials_kind}
  SUNDIALS::sunnonlinsolnewton_${_sundials_kind}
  SUNDIALS::sunnonlinsolfixedpoint_${_sundials_kind})
