// Message passing between the master and its workers without blocking calls:
// with more ranks than cores, a blocking MPI call spins and takes the CPU from
// the ranks doing the work. Every message goes as a fixed 16-byte header
// (its size) and then its bytes; a receive for the next header is posted for
// every peer at all times, so each peer is heard as soon as it speaks and no
// single wildcard receive serialises them. Sends are MPI_Isend, kept until
// complete. When there is nothing to do, wait() sleeps in growing steps
// instead of spinning: up to a millisecond, then up to a hundredth of the time
// waited so far (10 ms at most).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace springbok::mpi {

struct Frame {
  int peer = -1;
  std::vector<char> bytes;
};

struct TrafficCounters {
  std::uint64_t sent = 0, received = 0;              // messages (headers not counted)
  std::uint64_t bytes_sent = 0, bytes_received = 0;
};

class Session;

// MPI's requests and buffers stay in endpoint.cpp: no room but this one sees an MPI type.
class Endpoint {
 public:
  // peers: the ranks of the session's world this endpoint talks to.
  Endpoint(const Session& session, std::vector<int> peers);
  ~Endpoint();
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  void send(int peer, std::vector<char> bytes);

  // A message that has arrived, if any; never blocks.
  std::optional<Frame> poll();

  // The next message, sleeping between polls; none after `timeout`.
  std::optional<Frame> wait(std::chrono::duration<double> timeout);

  // Waits (sleeping) until every send has completed, but those to `except`
  // (peers that may never receive them: a stopped process).
  void flush(const std::vector<int>& except = {});

  bool sending() const;
  const TrafficCounters& traffic() const;

 private:
  struct Channels;
  std::unique_ptr<Channels> channels_;
};

}  // namespace springbok::mpi
