# The Python module's tests (pytest, Debian's python3-pytest), one ctest test
# per file, each importing the module from the build folder and running the
# command line from there for comparison.
if(NOT SPRINGBOK_PYTHON)
  return()
endif()
file(GLOB _springbok_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_test IN LISTS _springbok_python_tests)
  get_filename_component(_name ${_test} NAME_WE)
  add_test(NAME python_${_name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test})
  set_tests_properties(python_${_name} PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SPRINGBOK_BINARY=$<TARGET_FILE:springbok>;SPRINGBOK_SOURCE=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
