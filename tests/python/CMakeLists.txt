# The Python module's suites (pytest, Debian's python3-pytest) under ctest, label `python`: one
# ctest a file, so that ctest -j runs them side by side, on a scene swath synth makes first.
set(python_tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set(python_scene ${CMAKE_CURRENT_BINARY_DIR}/scene)
file(REMOVE_RECURSE ${python_tmp})
file(MAKE_DIRECTORY ${python_tmp})
add_test(NAME python.scene COMMAND swath synth ${python_scene} --size 64 --seed 5 --threads 2)
set_tests_properties(python.scene PROPERTIES LABELS python FIXTURES_SETUP python_scene)

set(python_environment
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1"
  "SWATH_PROGRAM=$<TARGET_FILE:swath>"
  "SWATH_SHARED_DIR=${SWATH_SHARED_DIR}"
  "SWATH_TEST_SCENE=${python_scene}"
  "SWATH_TEST_TMP=${python_tmp}")

file(GLOB python_suites CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(suite IN LISTS python_suites)
  get_filename_component(name ${suite} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python FIXTURES_REQUIRED python_scene
                       ENVIRONMENT "${python_environment}")
endforeach()

# The stubs describe the module: mypy --strict accepts a program using every binding.
find_program(SWATH_MYPY mypy)
if(SWATH_MYPY)
  add_test(NAME python.mypy_stubs
           COMMAND ${Python3_EXECUTABLE} -m mypy --strict --no-incremental --cache-dir=/dev/null
                   ${CMAKE_CURRENT_SOURCE_DIR}/typing_example.py)
  set_tests_properties(python.mypy_stubs PROPERTIES LABELS python
                       ENVIRONMENT "MYPYPATH=${PROJECT_BINARY_DIR}/python")
endif()

# cmake --install puts the package where Debian's python3 looks (lib/python3/dist-packages).
add_test(NAME python.installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install
                 -DINSTALL_DIR=${SWATH_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE}
                 -DISD=${python_scene}/frame.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_package.cmake)
set_tests_properties(python.installed_package PROPERTIES LABELS "python;install"
                     FIXTURES_REQUIRED python_scene TIMEOUT 600)
