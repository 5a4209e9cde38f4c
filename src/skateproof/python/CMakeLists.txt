# The Python package `skateproof` (docs/python.md): skateproof/__init__.py over the pybind11
# extension skateproof._core. In the build tree it is BUILD/python/skateproof (PYTHONPATH=
# BUILD/python); `cmake --install` puts it in SKATEPROOF_PYTHON_INSTALL_DIR under the prefix.
pybind11_add_module(skateproof_python MODULE module.cpp)
set_target_properties(skateproof_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/skateproof)
target_link_libraries(skateproof_python PRIVATE
  skateproof::certify skateproof::appendix skateproof::checker skateproof::gate skateproof::sim
  skateproof::campaign skateproof::io cli_map cli_json TBB::tbb nlohmann_json::nlohmann_json)
# pybind11 hides the module's symbols; the library is linked in whole (static archives).
set(SKATEPROOF_PY_FILES skateproof/__init__.py)
set(_py_out "")
foreach(f ${SKATEPROOF_PY_FILES})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f}
            ${PROJECT_BINARY_DIR}/python/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND _py_out ${PROJECT_BINARY_DIR}/python/${f})
endforeach()
add_custom_target(skateproof_python_files ALL DEPENDS ${_py_out})
add_dependencies(skateproof_python skateproof_python_files)

# Debian's python3 reads PREFIX/lib/python3.X/dist-packages (/usr/local by default).
set(SKATEPROOF_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where `cmake --install` puts the package skateproof (relative: under the prefix)")
install(TARGETS skateproof_python LIBRARY DESTINATION ${SKATEPROOF_PYTHON_INSTALL_DIR}/skateproof)
install(FILES ${SKATEPROOF_PY_FILES} DESTINATION ${SKATEPROOF_PYTHON_INSTALL_DIR}/skateproof)
