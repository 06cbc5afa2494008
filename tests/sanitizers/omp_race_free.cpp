// A race-free OpenMP loop: each thread writes its own elements, read after
// the loop's barrier. Built with g++ -fopenmp -fsanitize=thread, TSan does
// not see libgomp's barrier (libgomp is not instrumented) and may report a
// race; built with clang and run under Archer (launch/test_threads.sh), it
// does not. docs/RELIABILITY.md counts the reports over 20 runs.
#include <cstdio>
#include <vector>

int main() {
  std::vector<double> v(4096, 0.0);
  for (int round = 0; round < 50; ++round) {
#pragma omp parallel for
    for (int i = 0; i < static_cast<int>(v.size()); ++i) v[i] += i * 0.5;
  }
  double sum = 0.0;
  for (const double x : v) sum += x;
  std::printf("%g\n", sum);
  return 0;
}
