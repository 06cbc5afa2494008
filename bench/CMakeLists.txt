# Throughput benchmarks (docs/PERFORMANCE.md).
#  springbok_bench       library: benchmark scenes, the naive baseline, the
#                        interleaved-median measurement, the standard table and its
#                        JSON/text report, memory per mass/spring, machine info.
#                        Used by `springbok bench` (cli/bench_command.cpp).
#  springbok_benchmarks  Google Benchmark executable, one benchmark per table row,
#                        feature variant and baseline, and the ceilings of the
#                        design on this CPU (not part of ctest).
#  step_allocations      checks, registered with ctest (correctness, not timings):
#                        step() allocates nothing after make_scratch
#                        (step_allocations); the memory field lists cover every heap
#                        byte of Model, StepScratch and State (memory_field_list).
#  naive_check           prints how far the naive baseline's trajectory is from
#                        springbok's on the bouncing cube (not a test).
#  fixed_run             a fixed amount of stepping (the same-shape batch on a given
#                        target and width; the 3x3x3 lattice with or without the
#                        ledger), for instruction counts under callgrind (not a test).
#  materials_batch       robot-seconds per second of 64 materials genomes on a solid
#                        N^3 block, with what earlier builds have too (not a test).
find_package(benchmark REQUIRED)


add_library(springbok_bench STATIC
  bench_scenes.cpp
  naive_baseline.cpp
  throughput.cpp
  standard_report.cpp
  busy_core.cpp
  memory.cpp
  machine.cpp
  report.cpp
)
target_include_directories(springbok_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_bench PUBLIC springbok_core nlohmann_json::nlohmann_json
  PRIVATE springbok_evolution OpenMP::OpenMP_CXX)

add_executable(springbok_benchmarks springbok_benchmarks.cpp ceiling_benchmarks.cpp)
target_link_libraries(springbok_benchmarks PRIVATE springbok_bench benchmark::benchmark)
set_target_properties(springbok_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(step_allocations step_allocations.cpp)
target_link_libraries(step_allocations PRIVATE springbok_bench)
add_test(NAME step_allocations COMMAND step_allocations --steps)
add_test(NAME memory_field_list COMMAND step_allocations --memory-fields)
set_tests_properties(step_allocations memory_field_list PROPERTIES LABELS bench TIMEOUT 120)

add_executable(naive_check naive_check.cpp)
target_link_libraries(naive_check PRIVATE springbok_bench)

# a fixed amount of stepping, for counting instructions under callgrind
add_executable(fixed_run fixed_run.cpp)
target_link_libraries(fixed_run PRIVATE springbok_bench)

# a materials population on a solid block through the evolution path, timed
add_executable(materials_batch materials_batch.cpp)
target_link_libraries(materials_batch PRIVATE springbok_evolution)

# the master's dispatch cost with synthetic evaluations, under mpirun (docs/SCALING.md)
add_executable(springbok_dispatch_bench dispatch_bench.cpp)
target_link_libraries(springbok_dispatch_bench PRIVATE springbok_master springbok_worker CLI11::CLI11
  nlohmann_json::nlohmann_json)
