# The Python module: `import swath`, a package of pure-Python glue (swath/) around the compiled
# bindings (_swath), laid out in build/python/swath so that PYTHONPATH=build/python imports it
# from the build tree, and installed under SWATH_PYTHON_INSTALL_DIR/swath.
file(GLOB python_binding_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# NO_EXTRAS: no link-time optimisation (the engine is not built for it) and no stripping.
pybind11_add_module(swath_python MODULE NO_EXTRAS ${python_binding_sources})
target_link_libraries(swath_python PRIVATE swath::engine)
swath_set_warnings(swath_python)

set(SWATH_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/swath")
set_target_properties(swath_python PROPERTIES
  OUTPUT_NAME _swath
  LIBRARY_OUTPUT_DIRECTORY "${SWATH_PYTHON_PACKAGE_DIR}")

# The package's Python files and type stubs, copied next to the extension at build time.
file(GLOB python_package_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/swath/*.py"
     "${CMAKE_CURRENT_SOURCE_DIR}/swath/*.pyi" "${CMAKE_CURRENT_SOURCE_DIR}/swath/py.typed")
set(python_package_copies)
foreach(file IN LISTS python_package_files)
  get_filename_component(name "${file}" NAME)
  add_custom_command(OUTPUT "${SWATH_PYTHON_PACKAGE_DIR}/${name}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different "${file}" "${SWATH_PYTHON_PACKAGE_DIR}/${name}"
                     DEPENDS "${file}" VERBATIM)
  list(APPEND python_package_copies "${SWATH_PYTHON_PACKAGE_DIR}/${name}")
endforeach()
add_custom_target(swath_python_package ALL DEPENDS ${python_package_copies})
add_dependencies(swath_python swath_python_package)

install(TARGETS swath_python LIBRARY DESTINATION "${SWATH_PYTHON_INSTALL_DIR}/swath")
install(FILES ${python_package_files} DESTINATION "${SWATH_PYTHON_INSTALL_DIR}/swath")
