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

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <list>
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

class Endpoint {
 public:
  // peers: the ranks of `comm` this endpoint talks to.
  Endpoint(MPI_Comm comm, std::vector<int> peers);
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

  bool sending() const { return !outgoing_.empty(); }
  const TrafficCounters& traffic() const { return traffic_; }

 private:
  struct Header {
    std::uint64_t bytes = 0;
    std::uint64_t magic = 0;
  };
  struct Incoming {
    int peer = -1;
    Header header{};
    std::vector<char> payload;
    bool in_payload = false;    // the header has come; the payload receive is posted
  };
  struct Outgoing {
    int peer = -1;
    Header header{};
    std::vector<char> bytes;
    MPI_Request requests[2] = {MPI_REQUEST_NULL, MPI_REQUEST_NULL};
  };

  void post_header(std::size_t slot);
  void progress_sends();
  bool flushed(const std::vector<int>& except) const;

  MPI_Comm comm_;
  std::vector<Incoming> incoming_;            // one per peer
  std::vector<MPI_Request> receives_;         // incoming_[i]'s current receive
  std::list<Outgoing> outgoing_;             // a list: MPI holds pointers into its elements
  std::deque<Frame> arrived_;
  std::vector<int> completed_;
  TrafficCounters traffic_;
};

}  // namespace springbok::mpi
