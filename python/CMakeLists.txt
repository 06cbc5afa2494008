# The Python module `import springbok` (docs/PYTHON.md): a pybind11 extension,
# springbok/_springbok*.so, beside the package's __init__.py and type stubs in
# the build folder's python/springbok/, so PYTHONPATH=BUILD/python imports it.
# Debian's pybind11 and Python: /usr/bin/python3 unless Python_EXECUTABLE says.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(_springbok MODULE
  module.cpp
  errors.cpp
  arrays.cpp
  scene_binding.cpp
  scene_arrays.cpp
  frames.cpp
  run_settings.cpp
  simulate_binding.cpp
  batch_binding.cpp
  simulation_binding.cpp
  genome_binding.cpp
  genome_values.cpp
  config_object.cpp
  run_binding.cpp
)
target_link_libraries(_springbok PRIVATE springbok_core springbok_body springbok_evolution springbok_io springbok_run_files)
set(_springbok_package ${CMAKE_BINARY_DIR}/python/springbok)
set_target_properties(_springbok PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_springbok_package})

# the package's pure-Python files, copied next to the extension at build time
set(_springbok_package_files springbok/__init__.py springbok/__init__.pyi springbok/_springbok.pyi springbok/py.typed)
foreach(_file IN LISTS _springbok_package_files)
  configure_file(${_file} ${CMAKE_BINARY_DIR}/python/${_file} COPYONLY)
endforeach()

# `cmake --install build` puts the package in the interpreter's site folder
# under the prefix (Debian's python3 looks in PREFIX/lib/python3.X/dist-packages
# for /usr/local); a virtual environment's or any other: -DSPRINGBOK_PYTHON_SITE=DIR
set(SPRINGBOK_PYTHON_SITE "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the springbok package (relative: under the prefix)")
install(TARGETS _springbok LIBRARY DESTINATION ${SPRINGBOK_PYTHON_SITE}/springbok COMPONENT python)
install(FILES ${_springbok_package_files} DESTINATION ${SPRINGBOK_PYTHON_SITE}/springbok COMPONENT python)
