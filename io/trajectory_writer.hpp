// Writes a run's frames to an HDF5 trajectory file (positions, velocities, spring
// tensions and the energy ledger per frame) with an XDMF sidecar for ParaView.
// Layout: see the comment at the top of trajectory_writer.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/simulation.hpp"
#include "io/xdmf_sidecar.hpp"

namespace springbok {

struct Model;
struct State;

// What the file records about where the run came from.
struct TrajectoryInfo {
  std::string scene_text;    // the scene TOML as read
  std::string scene_source;  // its file name, or a description of a built-in scene
  std::uint64_t every = 1;   // steps between frames
  // the XDMF sidecar and the per-frame views it reads (about 0.1 ms and 0.5 KB
  // per frame and series to write: io/xdmf_sidecar.hpp)
  bool xdmf = true;
};

// Frames are buffered and appended in batches; every batch is followed by a flush
// of the file, so what is on disk stays readable if the process dies (at most 64
// frames or about a second of wall time is lost).
class TrajectoryWriter final : public FrameObserver {
 public:
  // Creates (truncates) the file and writes the model's static data.
  // Throws std::runtime_error naming the path and what failed.
  TrajectoryWriter(const std::string& path, const Model& model, const TrajectoryInfo& info);
  ~TrajectoryWriter() override;  // closes; never throws

  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  void on_frame(const Model& model, const State& state, const LedgerSample& ledger) override;

  // Appends the buffered frames and flushes the file to disk.
  void flush();

  // Flushes, closes the file and writes the XDMF sidecar (when asked for); later
  // calls do nothing.
  // The file's "status" attribute says "running" until a close that is told how
  // the run ended ("ok", "diverged", "interrupted": core/simulation.hpp); the
  // destructor's close leaves it so.
  void close();
  void close(RunStatus status);

  std::uint64_t frames() const;  // frames received so far
  const std::string& path() const;
  const std::string& xdmf_path() const;  // empty without a sidecar

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace springbok
