# cmake --install into a scratch prefix, then the installed package imports (and builds a model)
# from <prefix>/${INSTALL_DIR} alone, not from the build tree.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
set(site ${WORK_DIR}/${INSTALL_DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} PYTHONDONTWRITEBYTECODE=1
          ${PYTHON} -c "import swath, sys; assert swath.__file__.startswith(sys.argv[1]), swath.__file__; m = swath.SensorModel(sys.argv[2]); print(swath.__file__, m.model_name)"
          ${site} ${ISD}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package does not import: ${err}")
endif()
foreach(file __init__.py _swath.pyi utilities.pyi py.typed)
  if(NOT EXISTS ${site}/swath/${file})
    message(FATAL_ERROR "${file} is not installed under ${site}/swath")
  endif()
endforeach()
message(STATUS "${out}")
