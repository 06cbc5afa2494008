include(GoogleTest)

# springbok_tests: every program ctest runs, and nothing else (no benchmarks),
# for a build that only tests (launch/test_sanitizers.sh, launch/test_threads.sh)
if(NOT TARGET springbok_tests)
  add_custom_target(springbok_tests)
endif()

# springbok_add_test(NAME source... LIBS lib...): one GoogleTest binary, its
# cases registered with ctest one by one.
function(springbok_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SPRINGBOK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPRINGBOK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(springbok_tests ${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()
