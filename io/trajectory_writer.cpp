// On-disk layout (F frames, N masses, S springs; float64 unless noted):
//   /springs    (S, 2) int32  endpoint mass indices
//   /masses     (N)           mass of each node [kg]
//   /cable      (S) uint8     1 for tension-only springs
//   /stiffness  (S)           k of every spring [N/m]
//   /rest       (S)           L0_init of every spring [m]
//   /time       (F)           [s]
//   /positions  (F, N, 3)     [m]
//   /velocities (F, N, 3)     [m/s]
//   /tension    (F, S)        signed axial force, > 0 when stretched [N]
//   /energy/{kinetic, gravity, spring, ground, dissipated, actuation}  (F) [J]
// The per-frame datasets are chunked along F and grow by one batch of frames at a
// time. Root attributes: scene, scene_source, dt, duration, integrator, omega,
// gravity[3], damping, drag, ground_enabled, ground_stiffness, mu_s, mu_k,
// friction_normal, every, format = "springbok-trajectory", format_version = 1,
// status (how the run ended: "ok", "diverged", "interrupted", or "running" while
// it runs or when it died), and the build that wrote it: springbok_version,
// _commit, _build_type, _compiler, _simd.
// Every dataset carries a "units" attribute.
//
//   /frames/{positions, velocities, tension}/<f>  one frame of that series, a
//                 virtual dataset over it (no copy), for the XDMF sidecar
//                 (io/xdmf_sidecar.hpp); tension's only when S > 0; none
//                 when the sidecar is not wanted
// The file keeps HDF5's oldest (default) format: no superblock "open for writing"
// flag, so a file left behind by a crash opens without h5clear, and any HDF5 1.8+
// reader (ParaView included) can read it.
#include "io/trajectory_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "core/forces.hpp"
#include "core/model.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "io/file_format.hpp"
#include "io/hdf5_helpers.hpp"
#include "io/xdmf_sidecar.hpp"

namespace springbok {

namespace {

using namespace h5;

constexpr std::size_t kFlushFrames = 64;          // frames between flushes at most
constexpr double kFlushSeconds = 1.0;             // wall time between flushes at most
constexpr std::size_t kBatchBytes = 4u << 20;     // memory a batch may take
constexpr hsize_t kMinChunkBytes = 64u << 10;
constexpr hsize_t kMaxChunkBytes = 1u << 20;

// Chunk of a per-frame dataset: whole frames, enough of them for at least 64 KiB
// but no more than the run is expected to have (chunks are allocated whole); a
// frame above 1 MiB is cut along its first axis (masses or springs) instead.
std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& frame_dims, hsize_t expected_frames) {
  std::vector<hsize_t> chunk{1};
  hsize_t frame_bytes = sizeof(double);
  for (const hsize_t d : frame_dims) {
    chunk.push_back(std::max<hsize_t>(d, 1));
    frame_bytes *= chunk.back();
  }
  if (frame_bytes < kMinChunkBytes) {
    chunk[0] = std::min((kMinChunkBytes + frame_bytes - 1) / frame_bytes,
                        std::max<hsize_t>(expected_frames, 1));
  } else if (frame_bytes > kMaxChunkBytes) {
    const hsize_t row_bytes = frame_bytes / chunk[1];
    chunk[1] = std::max<hsize_t>(kMaxChunkBytes / row_bytes, 1);
  }
  return chunk;
}

// An extendible float64 dataset with frames along its first axis, and the
// values of the frames received but not yet written.
struct Series {
  const char* name = "";
  Hid dataset;
  std::vector<hsize_t> frame_dims;  // shape of one frame
  std::size_t frame_values = 1;     // values per frame
  std::vector<double> pending;
  Hid views;                        // group of its one-frame views, when it has them
};

Series create_series(hid_t owner, const char* name, const std::vector<hsize_t>& frame_dims,
                     hsize_t expected_frames, const char* units, const std::string& path) {
  const std::string what = std::string("cannot create dataset ") + name;
  Series s;
  s.name = name;
  s.frame_dims = frame_dims;
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED};
  for (const hsize_t d : frame_dims) {
    s.frame_values *= d;
    dims.push_back(d);
    // a chunk must fit inside fixed dimensions, which an empty one cannot
    max_dims.push_back(d == 0 ? H5S_UNLIMITED : d);
  }
  const int rank = static_cast<int>(dims.size());
  Hid space = checked(H5Screate_simple(rank, dims.data(), max_dims.data()), H5Sclose, path, what);
  Hid properties = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, what);
  const std::vector<hsize_t> chunk = chunk_shape(frame_dims, expected_frames);
  check(H5Pset_chunk(properties.get(), rank, chunk.data()), path, what);
  s.dataset = checked(H5Dcreate2(owner, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                 properties.get(), H5P_DEFAULT),
                      H5Dclose, path, what);
  write_string(s.dataset.get(), "units", units, path);
  return s;
}

// Grows the dataset by `frames` and writes the pending values there.
void append(Series& s, hsize_t first_frame, hsize_t frames, const std::string& path) {
  const std::string what = std::string("cannot append to dataset ") + s.name;
  std::vector<hsize_t> dims{first_frame + frames};
  dims.insert(dims.end(), s.frame_dims.begin(), s.frame_dims.end());
  check(H5Dset_extent(s.dataset.get(), dims.data()), path, what);
  if (s.frame_values > 0) {
    const int rank = static_cast<int>(dims.size());
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = first_frame;
    count[0] = frames;
    Hid file_space = checked(H5Dget_space(s.dataset.get()), H5Sclose, path, what);
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                              count.data(), nullptr),
          path, what);
    Hid memory_space = checked(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, path, what);
    check(H5Dwrite(s.dataset.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                   H5P_DEFAULT, s.pending.data()),
          path, what);
  }
  s.pending.clear();
}

// Adds the views /frames/<series>/<f> of frames [first, first + frames), each
// a virtual dataset mapping all of itself onto that frame of the series.
void add_frame_views(Series& s, hsize_t first, hsize_t frames, const std::string& path) {
  if (s.views.get() < 0) return;
  const std::string what = std::string("cannot add views of dataset ") + s.name;
  std::vector<hsize_t> dims{first + frames};
  dims.insert(dims.end(), s.frame_dims.begin(), s.frame_dims.end());
  const int rank = static_cast<int>(dims.size());
  Hid source = checked(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose, path, what);
  Hid view_space = checked(H5Screate_simple(rank - 1, s.frame_dims.data(), nullptr), H5Sclose,
                           path, what);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  count[0] = 1;
  const std::string series = std::string("/") + s.name;
  for (hsize_t f = first; f < first + frames; ++f) {
    start[0] = f;
    check(H5Sselect_hyperslab(source.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                              nullptr),
          path, what);
    Hid properties = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, what);
    check(H5Pset_virtual(properties.get(), view_space.get(), ".", series.c_str(), source.get()),
          path, what);
    // an absolute path: the name is frame_view_path's alone
    checked(H5Dcreate2(s.views.get(), frame_view_path(s.name, f).c_str(), H5T_IEEE_F64LE, view_space.get(), H5P_DEFAULT,
                       properties.get(), H5P_DEFAULT),
            H5Dclose, path, what);
  }
}

const char* friction_normal_name(FrictionNormal normal) {
  return normal == FrictionNormal::reaction ? "reaction" : "applied";
}

}  // namespace

// ---------------------------------------------------------------------------

struct TrajectoryWriter::Impl {
  std::string path, xdmf_path;
  std::size_t n_masses = 0, n_springs = 0;

  Hid file;
  Series time, positions, velocities, tension;
  Series kinetic, gravity, spring, ground, dissipated, actuation;

  std::size_t batch_capacity = 1;  // frames held before they are written
  std::size_t pending_frames = 0;
  std::uint64_t written_frames = 0;
  std::vector<double> times;       // of every frame received, for the sidecar
  std::chrono::steady_clock::time_point last_flush;
  bool closed = false;
  bool broken = false;  // a write failed: the datasets may disagree in length

  std::vector<Series*> all_series() {
    return {&time,   &positions, &velocities, &tension,    &kinetic,
            &gravity, &spring,   &ground,     &dissipated, &actuation};
  }

  void write_pending() {
    if (pending_frames == 0) return;
    broken = true;
    for (Series* s : all_series()) {
      append(*s, written_frames, pending_frames, path);
      add_frame_views(*s, written_frames, pending_frames, path);
    }
    written_frames += pending_frames;
    pending_frames = 0;
    broken = false;
  }

  void flush() {
    write_pending();
    check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), path, "cannot flush the file");
    last_flush = std::chrono::steady_clock::now();
  }

  // Closes every id, the file last; false when any close failed.
  bool release() {
    bool ok = true;
    for (Series* s : all_series()) ok = s->views.reset() && s->dataset.reset() && ok;
    return file.reset() && ok;
  }
};

TrajectoryWriter::TrajectoryWriter(const std::string& path, const Model& model,
                                   const TrajectoryInfo& info)
    : impl_(std::make_unique<Impl>()) {
  // errors are reported as exceptions, not printed by the library
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);

  Impl& w = *impl_;
  w.path = path;
  if (info.xdmf) w.xdmf_path = xdmf_path_for(path);
  w.n_masses = model.n_masses;
  w.n_springs = model.n_springs;
  const hsize_t n = model.n_masses, s = model.n_springs;

  w.file = checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                   path, "cannot create the file");
  const hid_t root = w.file.get();

  // static data
  std::vector<std::int32_t> ends(2 * model.n_springs);
  for (std::size_t i = 0; i < model.n_springs; ++i) {
    ends[2 * i] = model.spring_a[i];
    ends[2 * i + 1] = model.spring_b[i];
  }
  write_dataset(root, "springs", H5T_STD_I32LE, H5T_NATIVE_INT32, {s, 2}, ends.data(), "1", path);
  write_dataset(root, "masses", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n}, model.mass.data(), "kg",
                path);
  const std::vector<std::uint8_t> cables(model.spring.cable.begin(), model.spring.cable.end());
  write_dataset(root, "cable", H5T_STD_U8LE, H5T_NATIVE_UINT8, {s}, cables.data(), "1",
                path);
  // the viewer colours springs by material from these, without the scene text
  write_dataset(root, "stiffness", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {s}, model.spring.k.data(),
                "N/m", path);
  write_dataset(root, "rest", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {s}, model.spring.rest.data(), "m",
                path);

  // per-frame data; a run longer than expected only gets more chunks
  const double steps = std::round(model.sim.duration / model.sim.dt);
  const double expected =
      info.every > 0 ? std::floor(steps / static_cast<double>(info.every)) + 1 : 1;
  const auto frames = static_cast<hsize_t>(std::min(expected, 1e9));
  w.time = create_series(root, "time", {}, frames, "s", path);
  w.positions = create_series(root, "positions", {n, 3}, frames, "m", path);
  w.velocities = create_series(root, "velocities", {n, 3}, frames, "m/s", path);
  w.tension = create_series(root, "tension", {s}, frames, "N", path);
  if (info.xdmf) {
    Hid frames_group = checked(H5Gcreate2(root, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               H5Gclose, path, "cannot create group frames");
    for (Series* series : {&w.positions, &w.velocities, &w.tension}) {
      if (series->frame_values == 0) continue;
      series->views = checked(H5Gcreate2(frames_group.get(), series->name, H5P_DEFAULT,
                                         H5P_DEFAULT, H5P_DEFAULT),
                              H5Gclose, path, std::string("cannot create group frames/") +
                                              series->name);
    }
  }
  {
    Hid energy = checked(H5Gcreate2(root, "energy", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         H5Gclose, path, "cannot create group energy");
    const hid_t group = energy.get();
    w.kinetic = create_series(group, "kinetic", {}, frames, "J", path);
    w.gravity = create_series(group, "gravity", {}, frames, "J", path);
    w.spring = create_series(group, "spring", {}, frames, "J", path);
    w.ground = create_series(group, "ground", {}, frames, "J", path);
    w.dissipated = create_series(group, "dissipated", {}, frames, "J", path);
    w.actuation = create_series(group, "actuation", {}, frames, "J", path);
  }

  // what the run was
  const SimulationParams& sim = model.sim;
  write_string(root, "format", kTrajectoryFormat, path);
  write_int(root, "format_version", 1, path);
  write_string(root, "scene", info.scene_text, path);
  write_string(root, "scene_source", info.scene_source, path);
  write_double(root, "dt", sim.dt, path);
  write_double(root, "duration", sim.duration, path);
  write_string(root, "integrator", std::string(integrator_name(sim.integrator)), path);
  write_double(root, "omega", sim.omega, path);
  write_attribute(root, "gravity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}, sim.gravity.data(),
                  path);
  write_double(root, "damping", sim.damping, path);
  write_double(root, "drag", sim.drag, path);
  write_int(root, "ground_enabled", model.ground.enabled ? 1 : 0, path);
  write_double(root, "ground_stiffness", model.ground.stiffness, path);
  write_double(root, "mu_s", model.ground.mu_s, path);
  write_double(root, "mu_k", model.ground.mu_k, path);
  write_string(root, "friction_normal", friction_normal_name(model.ground.normal), path);
  write_attribute(root, "every", H5T_STD_U64LE, H5T_NATIVE_UINT64, {}, &info.every, path);
  write_build_attributes(root, path);
  write_string(root, "status", "running", path);

  std::size_t frame_bytes = 0;
  for (Series* series : w.all_series()) frame_bytes += series->frame_values * sizeof(double);
  w.batch_capacity = std::clamp<std::size_t>(kBatchBytes / std::max<std::size_t>(frame_bytes, 1), 1,
                                             kFlushFrames);
  for (Series* series : w.all_series())
    series->pending.reserve(w.batch_capacity * series->frame_values);

  w.flush();
}

TrajectoryWriter::~TrajectoryWriter() {
  try {
    close();
  } catch (...) {
    // a destructor must not throw; call close() to hear about failures
  }
}

void TrajectoryWriter::on_frame(const Model& model, const State& state,
                                const LedgerSample& ledger) {
  Impl& w = *impl_;
  if (w.closed) throw std::logic_error("trajectory " + w.path + ": frame received after close");
  if (w.broken) throw std::runtime_error("trajectory " + w.path + ": an earlier write failed");
  if (model.n_masses != w.n_masses || model.n_springs != w.n_springs || state.size() != w.n_masses)
    throw std::invalid_argument("trajectory " + w.path + ": frame of a model of another size");

  const std::size_t n = w.n_masses;
  w.time.pending.push_back(state.t);
  // interleave the state's x, y, z arrays into (mass, axis) rows
  for (auto [series, x, y, z] : {std::tuple{&w.positions, &state.x, &state.y, &state.z},
                                 std::tuple{&w.velocities, &state.vx, &state.vy, &state.vz}}) {
    std::vector<double>& out = series->pending;
    const std::size_t first = out.size();
    out.resize(first + 3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      out[first + 3 * i] = (*x)[i];
      out[first + 3 * i + 1] = (*y)[i];
      out[first + 3 * i + 2] = (*z)[i];
    }
  }
  {
    std::vector<double>& out = w.tension.pending;
    const std::size_t first = out.size();
    out.resize(first + w.n_springs);
    spring_tensions(model, state.t, state.x.data(), state.y.data(), state.z.data(),
                    out.data() + first);
  }
  w.kinetic.pending.push_back(ledger.terms.kinetic);
  w.gravity.pending.push_back(ledger.terms.gravity);
  w.spring.pending.push_back(ledger.terms.spring);
  w.ground.pending.push_back(ledger.terms.ground);
  w.dissipated.pending.push_back(ledger.dissipated);
  w.actuation.pending.push_back(ledger.actuation);
  w.times.push_back(state.t);
  ++w.pending_frames;

  const auto since_flush = std::chrono::steady_clock::now() - w.last_flush;
  if (w.pending_frames >= w.batch_capacity ||
      since_flush >= std::chrono::duration<double>(kFlushSeconds))
    w.flush();
}

void TrajectoryWriter::flush() {
  Impl& w = *impl_;
  if (w.closed) return;
  if (w.broken) throw std::runtime_error("trajectory " + w.path + ": an earlier write failed");
  w.flush();
}

void TrajectoryWriter::close(RunStatus status) {
  Impl& w = *impl_;
  if (w.closed || w.broken) return close();
  const hid_t root = w.file.get();
  check(H5Adelete(root, "status"), w.path, "cannot update the status");
  write_string(root, "status", std::string(run_status_name(status)), w.path);
  close();
}

void TrajectoryWriter::close() {
  Impl& w = *impl_;
  if (w.closed) return;
  w.closed = true;
  if (w.broken) {
    // the first failure was already reported; only let go of the file
    w.release();
    H5Eclear2(H5E_DEFAULT);
    return;
  }
  try {
    w.flush();
  } catch (...) {
    w.release();
    throw;
  }
  if (!w.release()) fail(w.path, "cannot close the file");
  if (!w.xdmf_path.empty())
    write_xdmf_sidecar(w.xdmf_path, {std::filesystem::path(w.path).filename().string(), w.n_masses,
                                    w.n_springs, w.times});
}

std::uint64_t TrajectoryWriter::frames() const { return impl_->times.size(); }

const std::string& TrajectoryWriter::path() const { return impl_->path; }

const std::string& TrajectoryWriter::xdmf_path() const { return impl_->xdmf_path; }

}  // namespace springbok
