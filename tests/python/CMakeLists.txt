# The Python package's tests (pytest, label "python", in the default suite): one CTest test
# per file, with the build tree's package on PYTHONPATH and /usr/bin/python3 (whose numpy and
# pytest are Debian's; python/CMakeLists.txt). No bytecode or pytest cache in the sources.
# Under the sanitizers the module needs their runtime loaded first (Python itself is not
# instrumented), and Python's own allocations are not leak-checked.
set(python_test_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SKINSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};SKINSIM_EXE=$<TARGET_FILE:skinsim>;MPLBACKEND=Agg")
if(SKINSIM_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND python_test_env "LD_PRELOAD=${asan_runtime}" "ASAN_OPTIONS=detect_leaks=0")
endif()
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t ${python_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python_${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 900
    ENVIRONMENT "${python_test_env}")
endforeach()
