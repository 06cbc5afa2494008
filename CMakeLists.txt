cmake_minimum_required(VERSION 3.25)
project(springbok VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C program
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# the libraries link into the Python module (python/) as well as the binary
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPRINGBOK_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(SPRINGBOK_BUILD_TESTS "Build the GoogleTest suite" ON)
# The simulator and its tests alone (no MPI, HDF5, logging or CLI): what a
# cross build for another architecture needs (launch/test_aarch64.sh).
option(SPRINGBOK_CORE_ONLY "Build only core/ and tests/core/" OFF)
# libFuzzer targets for every reader of files and messages (tests/fuzz/), with
# AddressSanitizer and UndefinedBehaviorSanitizer over all of springbok's code:
# clang only, in a build folder of its own (launch/test_fuzz.sh).
option(SPRINGBOK_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)

# -fno-math-errno lets GCC vectorise sqrt; -ffp-contract=off keeps results
# identical between builds (no fused multiply-add chosen by the optimiser).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-fno-math-errno -ffp-contract=off -Wall -Wextra -Wpedantic)
if(SPRINGBOK_NATIVE)
  add_compile_options(-march=native)
endif()
if(SPRINGBOK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPRINGBOK_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # every target gets the sanitizers' checks, the libraries the fuzz targets
  # read with their coverage too (below); the fuzz targets alone link
  # libFuzzer's main (tests/fuzz/CMakeLists.txt)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# A test build of its own under the compiler's sanitizers, e.g. address,undefined
# (launch/test_sanitizers.sh) or thread (launch/test_threads.sh): every target,
# libraries included, is instrumented and linked with the runtime. Empty, the
# build is unchanged. No recovery: the first finding ends the process, so a test
# fails on it instead of printing it and passing.
set(SPRINGBOK_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if(SPRINGBOK_SANITIZE)
  add_compile_options(-fsanitize=${SPRINGBOK_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SPRINGBOK_SANITIZE})
endif()

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(hwy REQUIRED)

if(SPRINGBOK_BUILD_TESTS)
  enable_testing()  # before the folders: bench/ registers correctness checks too
  find_package(GTest REQUIRED)
endif()

add_subdirectory(core)
if(SPRINGBOK_CORE_ONLY)
  if(SPRINGBOK_BUILD_TESTS)
    include(${PROJECT_SOURCE_DIR}/tests/add_test.cmake)
    add_subdirectory(tests/core)
  endif()
  return()
endif()

find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

add_subdirectory(body)
add_subdirectory(proto)
add_subdirectory(evolution)
add_subdirectory(mpi)
add_subdirectory(master)
add_subdirectory(worker)
add_subdirectory(io)
add_subdirectory(bench)
add_subdirectory(study)
add_subdirectory(run)
add_subdirectory(cli)
option(SPRINGBOK_PYTHON "Build the Python module (python/, docs/PYTHON.md)" ON)
if(SPRINGBOK_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(launch)

# `cmake --install build --prefix PREFIX`: PREFIX/bin/springbok and, under
# PREFIX/share/springbok/, what its commands run or read (as in the source
# tree: viewer/, study/, run/*.py, launch/, scenes/); the binary finds
# them beside itself (cli/source_tree.cpp)
install(TARGETS springbok RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY viewer DESTINATION ${CMAKE_INSTALL_DATADIR}/springbok
  PATTERN node_modules EXCLUDE PATTERN __pycache__ EXCLUDE)
install(FILES study/plot_study.py DESTINATION ${CMAKE_INSTALL_DATADIR}/springbok/study)
install(DIRECTORY run/ DESTINATION ${CMAKE_INSTALL_DATADIR}/springbok/run
  FILES_MATCHING PATTERN "*.py" PATTERN __pycache__ EXCLUDE)
install(DIRECTORY scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/springbok)

if(SPRINGBOK_FUZZ)
  foreach(_fuzzed springbok_core springbok_body springbok_proto springbok_evolution springbok_io)
    target_compile_options(${_fuzzed} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_subdirectory(tests/fuzz)
endif()
if(SPRINGBOK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
