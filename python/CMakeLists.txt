# python: the `skinsim` Python package (docs/python.md): the compiled module _skinsim
# (pybind11, over skinsim::simulation and the libraries the command line uses) and the pure
# Python package around it (python/skinsim/*.py). Built into build/python/skinsim, so
# PYTHONPATH=build/python imports it from the build tree; installed to
# ${SKINSIM_PYTHON_INSTALL_DIR}/skinsim. The interpreter: the top-level CMakeLists.txt.
set(SKINSIM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE PATH
  "Where `make install` puts the skinsim Python package (relative to the prefix)")

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO and no strip (the libraries it links are built without LTO).
pybind11_add_module(skinsim_python MODULE NO_EXTRAS ${python_sources})
set_target_properties(skinsim_python PROPERTIES OUTPUT_NAME _skinsim
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/skinsim)
target_link_libraries(skinsim_python PRIVATE skinsim::simulation skinsim::sweep
  skinsim::models skinsim::hardware_models skinsim::scenario skinsim::traces)
target_compile_definitions(skinsim_python PRIVATE SKINSIM_VERSION="${PROJECT_VERSION}")

# The pure-Python part, copied into the build tree (re-copied when a file changes).
file(GLOB python_package CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/skinsim/*.py)
foreach(f ${python_package})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/skinsim/${name} COPYONLY)
endforeach()

install(TARGETS skinsim_python LIBRARY DESTINATION ${SKINSIM_PYTHON_INSTALL_DIR}/skinsim)
install(FILES ${python_package} DESTINATION ${SKINSIM_PYTHON_INSTALL_DIR}/skinsim)
