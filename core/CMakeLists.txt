# The simulator: model, state, forces, integrators, energy, scenes. No MPI, HDF5,
# cereal or logging here.
add_library(springbok_core
  model.cpp
  spring_order.cpp
  primitives.cpp
  forces.cpp
  impulses.cpp
  step.cpp
  stiffness.cpp
  implicit_euler.cpp
  stability.cpp
  simd_target.cpp
  lane_view.cpp
  lane_kernel.cpp
  ledger.cpp
  ledger_blocks.cpp
  thread_choice.cpp
  step_team.cpp
  energy.cpp
  simulation.cpp
  stepper.cpp
  lane_group.cpp
  lane_schedule.cpp
  batch.cpp
  strict_toml.cpp
  scene.cpp
  file_text.cpp
  scene_time_step.cpp
  scene_writer.cpp
  build_info.cpp
)
# A sanitizer build checks the code that runs: compiling SIMD targets the
# machine cannot run (minutes for AVX-512 under ASan + UBSan) checks nothing.
option(SPRINGBOK_SIMD_THIS_CPU_ONLY "Compile only the SIMD targets this machine's CPU runs" OFF)
if(SPRINGBOK_SIMD_THIS_CPU_ONLY AND EXISTS /proc/cpuinfo AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  file(STRINGS /proc/cpuinfo _springbok_flags REGEX "^flags" LIMIT_COUNT 1)
  set(_springbok_unrunnable "")
  # the CPU features Highway's targets need (hwy/targets.cc)
  foreach(_pair "HWY_AVX3:avx512f avx512vl avx512dq avx512bw" "HWY_AVX2:avx2 fma bmi2 f16c"
                "HWY_SSE4:sse4_2 pclmulqdq aes")
    string(REPLACE ":" ";" _pair "${_pair}")
    list(GET _pair 0 _target)
    list(GET _pair 1 _needs)
    string(REPLACE " " ";" _needs "${_needs}")
    foreach(_flag IN LISTS _needs)
      if(NOT " ${_springbok_flags} " MATCHES " ${_flag} ")
        list(APPEND _springbok_unrunnable ${_target})
        break()
      endif()
    endforeach()
  endforeach()
  if(_springbok_unrunnable)
    message(STATUS "SIMD targets this CPU cannot run, not compiled: ${_springbok_unrunnable}")
    list(JOIN _springbok_unrunnable "|" _springbok_unrunnable)
    set_source_files_properties(lane_kernel.cpp PROPERTIES
      COMPILE_DEFINITIONS "SPRINGBOK_UNRUNNABLE_SIMD=(${_springbok_unrunnable})")
  endif()
endif()

# In the ASan + UBSan build of the tests and fuzzers (launch/asan_build.sh)
# the numerical kernels get AddressSanitizer alone, at -O2: the SIMD physics
# (every step of every test), implicit Euler's sparse solve and the stability
# limit's eigenvalues (Eigen). UBSan's checks and the fuzzers' coverage
# counters in them made the tests run 15-30 times slower than a release build,
# and a scene whose limit the release build finds in 35 ms took the scene
# fuzzer 10 s.
if(SPRINGBOK_FUZZ)
  set_property(SOURCE lane_kernel.cpp implicit_euler.cpp stiffness.cpp stability.cpp APPEND PROPERTY COMPILE_OPTIONS
               -fno-sanitize=undefined -fno-sanitize=fuzzer-no-link -O2)
endif()

target_include_directories(springbok_core PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# what core/build_info.hpp reports: the version and flags (at configure time)
# and the commit (at every build)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _springbok_bt)
get_property(_springbok_opts DIRECTORY PROPERTY COMPILE_OPTIONS)
list(JOIN _springbok_opts " " _springbok_opts)
set(SPRINGBOK_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_springbok_bt}} ${_springbok_opts}")
configure_file(build_flags.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_flags.hpp @ONLY)
add_custom_target(springbok_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp
  VERBATIM)
add_dependencies(springbok_core springbok_commit)
# PUBLIC: strict_toml.hpp, which evolution/ reads its configs with, speaks toml++ types,
# and stiffness.hpp Eigen's sparse matrices
target_link_libraries(springbok_core PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus Eigen3::Eigen
                                     PRIVATE hwy::hwy)
