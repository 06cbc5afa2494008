// How many candidates the master puts in one request to a worker. A lone
// worker takes the whole batch in one request, as the GA evaluating in-process
// does: a request ends in barriers where the worker's threads wait for its last
// robot, and there is no one to balance with. With several workers a request
// holds enough candidates to take about `target_request_s` (so messages cost
// little beside the work), but no more than lets every slot be refilled about
// twice a batch (for balance), at least a register of robots side by side for
// every thread of the worker, and never more than its share of the batch.
#pragma once

#include <cstddef>

namespace springbok::master {

struct RequestSizing {
  std::size_t workers = 1;
  int in_flight = 2;                    // requests outstanding per worker
  double target_request_s = 0.05;
  double seconds_per_candidate = 0.0;   // the running estimate; 0 while unknown
};

// For a worker of `threads` threads whose SIMD target steps `lanes` robots side by side.
std::size_t request_size(const RequestSizing& sizing, int threads, std::size_t lanes, std::size_t batch_size);

}  // namespace springbok::master
