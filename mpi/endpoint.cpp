#include "mpi/endpoint.hpp"

#include <mpi.h>

#include <algorithm>
#include <deque>
#include <list>
#include <stdexcept>
#include <string>
#include <thread>

#include "mpi/session.hpp"

namespace springbok::mpi {

namespace {

constexpr int kHeaderTag = 1;
constexpr int kPayloadTag = 2;
constexpr std::uint64_t kHeaderMagic = 0x53424f4b48445231ull;   // "SBOKHDR1"
// a header announcing more than this is refused: a corrupt or foreign sender
constexpr std::uint64_t kMaxMessageBytes = 1ull << 31;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(length)));
  }
}

}  // namespace

// What an endpoint keeps between calls: each peer's posted receive, the sends
// not yet complete, the messages arrived and not yet taken, and the counters.
struct Endpoint::Channels {
  Channels(MPI_Comm comm, std::vector<int> peers);
  ~Channels();

  void send(int peer, std::vector<char> bytes);
  std::optional<Frame> poll();
  std::optional<Frame> wait(std::chrono::duration<double> timeout);
  void flush(const std::vector<int>& except);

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

Endpoint::Channels::Channels(MPI_Comm comm, std::vector<int> peers) : comm_(comm) {
  incoming_.resize(peers.size());
  receives_.assign(peers.size(), MPI_REQUEST_NULL);
  completed_.resize(peers.size());
  for (std::size_t i = 0; i < peers.size(); ++i) {
    incoming_[i].peer = peers[i];
    post_header(i);
  }
}

Endpoint::Channels::~Channels() {
  // receives still posted at the end are cancelled so MPI_Finalize does not wait on them
  for (MPI_Request& r : receives_)
    if (r != MPI_REQUEST_NULL) {
      MPI_Cancel(&r);
      MPI_Request_free(&r);
    }
}

void Endpoint::Channels::post_header(std::size_t slot) {
  Incoming& in = incoming_[slot];
  in.in_payload = false;
  check(MPI_Irecv(&in.header, sizeof(Header), MPI_BYTE, in.peer, kHeaderTag, comm_, &receives_[slot]),
        "posting a receive");
}

void Endpoint::Channels::send(int peer, std::vector<char> bytes) {
  Outgoing& out = outgoing_.emplace_back();
  out.peer = peer;
  out.header = {bytes.size(), kHeaderMagic};
  out.bytes = std::move(bytes);
  check(MPI_Isend(&out.header, sizeof(Header), MPI_BYTE, peer, kHeaderTag, comm_, &out.requests[0]), "sending");
  if (!out.bytes.empty())
    check(MPI_Isend(out.bytes.data(), static_cast<int>(out.bytes.size()), MPI_BYTE, peer, kPayloadTag, comm_,
                    &out.requests[1]),
          "sending");
  ++traffic_.sent;
  traffic_.bytes_sent += out.bytes.size();
}

void Endpoint::Channels::progress_sends() {
  // sends complete in order per peer but not across peers: test them all
  for (auto it = outgoing_.begin(); it != outgoing_.end();) {
    int done = 0;
    check(MPI_Testall(2, it->requests, &done, MPI_STATUSES_IGNORE), "completing a send");
    it = done ? outgoing_.erase(it) : std::next(it);
  }
}

std::optional<Frame> Endpoint::Channels::poll() {
  progress_sends();
  // two rounds: a header may complete, then at once the payload it announces
  for (int round = 0; round < 2 && arrived_.empty() && !receives_.empty(); ++round) {
    int count = 0;
    check(MPI_Testsome(static_cast<int>(receives_.size()), receives_.data(), &count, completed_.data(),
                       MPI_STATUSES_IGNORE),
          "receiving");
    for (int c = 0; c < count && count != MPI_UNDEFINED; ++c) {
      const auto slot = static_cast<std::size_t>(completed_[c]);
      Incoming& in = incoming_[slot];
      if (!in.in_payload) {
        if (in.header.magic != kHeaderMagic || in.header.bytes > kMaxMessageBytes)
          throw std::runtime_error("rank " + std::to_string(in.peer) +
                                   " sent a message header that is not springbok's");
        if (in.header.bytes == 0) {
          arrived_.push_back({in.peer, {}});
          post_header(slot);
          continue;
        }
        in.payload.assign(in.header.bytes, 0);
        in.in_payload = true;
        check(MPI_Irecv(in.payload.data(), static_cast<int>(in.payload.size()), MPI_BYTE, in.peer, kPayloadTag,
                        comm_, &receives_[slot]),
              "posting a receive");
      } else {
        ++traffic_.received;
        traffic_.bytes_received += in.payload.size();
        arrived_.push_back({in.peer, std::move(in.payload)});
        in.payload = {};
        post_header(slot);
      }
    }
  }
  if (arrived_.empty()) return std::nullopt;
  Frame f = std::move(arrived_.front());
  arrived_.pop_front();
  return f;
}

std::optional<Frame> Endpoint::Channels::wait(std::chrono::duration<double> timeout) {
  using std::chrono::microseconds;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  auto pause = microseconds(5);
  for (;;) {
    if (auto f = poll()) return f;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return std::nullopt;
    std::this_thread::sleep_for(pause);
    // Up to a millisecond, then a hundredth of the time waited so far (at most
    // 10 ms): a late answer is noticed at most 1% late, and a master waiting
    // seconds for a generation wakes a hundred times a second, not a thousand,
    // each wake-up taking a core from a worker's thread for a moment.
    const auto waited = std::chrono::duration_cast<microseconds>(now - start);
    pause = std::min(std::max(std::min(pause * 2, microseconds(1000)), waited / 100), microseconds(10000));
  }
}

bool Endpoint::Channels::flushed(const std::vector<int>& except) const {
  return std::all_of(outgoing_.begin(), outgoing_.end(), [&](const Outgoing& out) {
    return std::find(except.begin(), except.end(), out.peer) != except.end();
  });
}

void Endpoint::Channels::flush(const std::vector<int>& except) {
  auto pause = std::chrono::microseconds(5);
  for (progress_sends(); !flushed(except); progress_sends()) {
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(1000));
  }
}

// the world is the only communicator springbok uses: every rank of the job
Endpoint::Endpoint(const Session&, std::vector<int> peers)
    : channels_(std::make_unique<Channels>(MPI_COMM_WORLD, std::move(peers))) {}

Endpoint::~Endpoint() = default;

void Endpoint::send(int peer, std::vector<char> bytes) { channels_->send(peer, std::move(bytes)); }

std::optional<Frame> Endpoint::poll() { return channels_->poll(); }

std::optional<Frame> Endpoint::wait(std::chrono::duration<double> timeout) { return channels_->wait(timeout); }

void Endpoint::flush(const std::vector<int>& except) { channels_->flush(except); }

bool Endpoint::sending() const { return !channels_->outgoing_.empty(); }

const TrafficCounters& Endpoint::traffic() const { return channels_->traffic_; }

}  // namespace springbok::mpi
