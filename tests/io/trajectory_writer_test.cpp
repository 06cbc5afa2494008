// The trajectory file read back with the HDF5 C API: shapes, exact frames, times,
// tension signs, the energy ledger, attributes, the XDMF sidecar, errors and
// what survives a process that dies without closing.
#include "io/trajectory_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/energy.hpp"
#include "core/model.hpp"
#include "core/primitives.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace springbok {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test under the build tree.
fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SPRINGBOK_BINARY_DIR) / "trajectory_writer_test" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A cube thrown onto the ground, breathing and damped, so
// every energy term and the ledger's dissipated and actuation terms move.
ModelSpec cube_spec(double duration) {
  ModelSpec spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = duration;
  spec.sim.damping = 0.9999;
  spec.ground.enabled = true;
  CubeParams cube;
  cube.center = {0.0, 0.0, 0.08};
  cube.velocity = {0.3, 0.0, -0.5};
  cube.material.amplitude = 0.1;
  add_cube(spec, cube);
  return spec;
}

// Two free masses joined by one spring of rest length 0.1 m, `length` apart.
ModelSpec pair_spec(double length) {
  ModelSpec spec;
  spec.sim.dt = 1e-4;
  spec.sim.duration = 2e-4;
  spec.sim.gravity = {0.0, 0.0, 0.0};
  MassSpec a, b;
  a.position = {0.0, 0.0, 1.0};
  b.position = {length, 0.0, 1.0};
  spec.masses = {a, b};
  SpringSpec s;
  s.a = 0;
  s.b = 1;
  s.k = 500.0;
  s.rest = 0.1;
  spec.springs = {s};
  return spec;
}

// Passes frames on to the writer and keeps the ledger samples it saw.
class Recorder final : public FrameObserver {
 public:
  explicit Recorder(FrameObserver& next) : next_(next) {}
  void on_frame(const Model& model, const State& state, const LedgerSample& ledger) override {
    samples.push_back(ledger);
    next_.on_frame(model, state, ledger);
  }
  std::vector<LedgerSample> samples;

 private:
  FrameObserver& next_;
};

struct Recorded {
  Model model;
  State initial, final;
  RunResult result;
  std::vector<LedgerSample> samples;
  fs::path h5;
};

// Runs the spec with a writer that frames every `every` steps, then closes it.
Recorded record(const ModelSpec& spec, std::uint64_t every, const fs::path& h5,
                const std::string& scene_text = "# scene\n") {
  Recorded r;
  r.model = build_model(spec);
  r.initial = initial_state(spec);
  r.final = r.initial;
  r.h5 = h5;
  TrajectoryWriter writer(h5.string(), r.model, {scene_text, "test scene", every});
  Recorder recorder(writer);
  RunOptions options;
  options.frame_every = every;
  options.observer = &recorder;
  r.result = run(r.model, r.final, options);
  writer.close();
  r.samples = recorder.samples;
  return r;
}

// ---------------------------------------------------------------------------
// reading back

class H5Id {
 public:
  H5Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  ~H5Id() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

H5Id open_file(const fs::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return H5Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
}

std::vector<hsize_t> dims_of(hid_t file, const char* name) {
  H5Id dataset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) return {};
  H5Id space(H5Dget_space(dataset.get()), H5Sclose);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space.get()));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

template <typename T>
std::vector<T> read_all(hid_t file, const char* name, hid_t memory_type) {
  H5Id dataset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) return {};
  H5Id space(H5Dget_space(dataset.get()), H5Sclose);
  std::vector<T> values(H5Sget_simple_extent_npoints(space.get()));
  if (!values.empty() &&
      H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    return {};
  return values;
}

std::vector<double> read_doubles(hid_t file, const char* name) {
  return read_all<double>(file, name, H5T_NATIVE_DOUBLE);
}

// Reads a string attribute of either kind (variable or fixed length).
std::string read_string_attribute(hid_t owner, const char* name) {
  H5Id attribute(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose);
  if (attribute.get() < 0) return "<missing>";
  H5Id type(H5Aget_type(attribute.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) return "<not a string>";
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    H5Id memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
    if (H5Aread(attribute.get(), memory.get(), &text) < 0 || !text) return "<unreadable>";
    std::string value(text);
    H5free_memory(text);
    return value;
  }
  std::string value(H5Tget_size(type.get()), '\0');
  H5Aread(attribute.get(), type.get(), value.data());
  return value.substr(0, value.find('\0'));
}

std::vector<double> read_double_attribute(hid_t owner, const char* name) {
  H5Id attribute(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose);
  if (attribute.get() < 0) return {};
  H5Id space(H5Aget_space(attribute.get()), H5Sclose);
  std::vector<double> values(H5Sget_simple_extent_npoints(space.get()));
  H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data());
  return values;
}

long long read_integer_attribute(hid_t owner, const char* name) {
  H5Id attribute(H5Aopen(owner, name, H5P_DEFAULT), H5Aclose);
  long long value = -12345;
  if (attribute.get() >= 0) H5Aread(attribute.get(), H5T_NATIVE_LLONG, &value);
  return value;
}

// Positions or velocities of frame `frame` as x, y, z arrays.
struct Frame {
  std::vector<double> x, y, z;
};

Frame frame_of(const std::vector<double>& rows, std::size_t frame, std::size_t n) {
  Frame f;
  for (std::size_t i = 0; i < n; ++i) {
    f.x.push_back(rows[(frame * n + i) * 3]);
    f.y.push_back(rows[(frame * n + i) * 3 + 1]);
    f.z.push_back(rows[(frame * n + i) * 3 + 2]);
  }
  return f;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

constexpr const char* kEnergyNames[] = {"/energy/kinetic", "/energy/gravity", "/energy/spring",
                                        "/energy/ground",  "/energy/dissipated",
                                        "/energy/actuation"};

// ---------------------------------------------------------------------------

TEST(TrajectoryWriter, DatasetShapesFollowTheRun) {
  const std::uint64_t every = 10;
  const Recorded r = record(cube_spec(0.05), every, scratch_dir() / "run.h5");
  ASSERT_EQ(r.result.status, RunStatus::ok);
  const hsize_t frames = r.result.steps / every + 1, n = r.model.n_masses, s = r.model.n_springs;
  ASSERT_EQ(r.result.steps, 500u);

  const H5Id file = open_file(r.h5);
  ASSERT_GE(file.get(), 0);
  EXPECT_EQ(dims_of(file.get(), "/time"), (std::vector<hsize_t>{frames}));
  EXPECT_EQ(dims_of(file.get(), "/positions"), (std::vector<hsize_t>{frames, n, 3}));
  EXPECT_EQ(dims_of(file.get(), "/velocities"), (std::vector<hsize_t>{frames, n, 3}));
  EXPECT_EQ(dims_of(file.get(), "/tension"), (std::vector<hsize_t>{frames, s}));
  for (const char* name : kEnergyNames)
    EXPECT_EQ(dims_of(file.get(), name), (std::vector<hsize_t>{frames})) << name;
  EXPECT_EQ(dims_of(file.get(), "/springs"), (std::vector<hsize_t>{s, 2}));
  EXPECT_EQ(dims_of(file.get(), "/masses"), (std::vector<hsize_t>{n}));
  EXPECT_EQ(dims_of(file.get(), "/cable"), (std::vector<hsize_t>{s}));

  const auto ends = read_all<std::int32_t>(file.get(), "/springs", H5T_NATIVE_INT32);
  ASSERT_EQ(ends.size(), 2 * s);
  for (std::size_t i = 0; i < s; ++i) {
    EXPECT_EQ(ends[2 * i], r.model.spring_a[i]);
    EXPECT_EQ(ends[2 * i + 1], r.model.spring_b[i]);
  }
  EXPECT_EQ(read_doubles(file.get(), "/masses"), r.model.mass);
  const std::vector<std::uint8_t> cables(r.model.spring.cable.begin(), r.model.spring.cable.end());
  EXPECT_EQ(read_all<std::uint8_t>(file.get(), "/cable", H5T_NATIVE_UINT8), cables);
  EXPECT_EQ(read_doubles(file.get(), "/stiffness"), r.model.spring.k);
  EXPECT_EQ(read_doubles(file.get(), "/rest"), r.model.spring.rest);
}

TEST(TrajectoryWriter, FirstFrameIsTheInitialStateExactly) {
  const Recorded r = record(cube_spec(0.02), 7, scratch_dir() / "run.h5");
  const H5Id file = open_file(r.h5);
  const std::size_t n = r.model.n_masses;
  const Frame p = frame_of(read_doubles(file.get(), "/positions"), 0, n);
  const Frame v = frame_of(read_doubles(file.get(), "/velocities"), 0, n);
  EXPECT_EQ(p.x, r.initial.x);
  EXPECT_EQ(p.y, r.initial.y);
  EXPECT_EQ(p.z, r.initial.z);
  EXPECT_EQ(v.x, r.initial.vx);
  EXPECT_EQ(v.y, r.initial.vy);
  EXPECT_EQ(v.z, r.initial.vz);
}

TEST(TrajectoryWriter, TimeIsFrameIndexTimesEveryTimesDt) {
  const std::uint64_t every = 25;
  const Recorded r = record(cube_spec(0.1), every, scratch_dir() / "run.h5");
  const H5Id file = open_file(r.h5);
  const auto time = read_doubles(file.get(), "/time");
  ASSERT_EQ(time.size(), r.result.steps / every + 1);
  for (std::size_t f = 0; f < time.size(); ++f)
    EXPECT_NEAR(time[f], static_cast<double>(f * every) * r.model.sim.dt, 1e-12) << "frame " << f;
}

TEST(TrajectoryWriter, LastFrameIsTheFinalStateExactly) {
  const std::uint64_t every = 20;
  const Recorded r = record(cube_spec(0.06), every, scratch_dir() / "run.h5");
  ASSERT_EQ(r.result.steps % every, 0u);
  const H5Id file = open_file(r.h5);
  const std::size_t n = r.model.n_masses, last = r.result.steps / every;
  const Frame p = frame_of(read_doubles(file.get(), "/positions"), last, n);
  const Frame v = frame_of(read_doubles(file.get(), "/velocities"), last, n);
  EXPECT_EQ(p.x, r.final.x);
  EXPECT_EQ(p.y, r.final.y);
  EXPECT_EQ(p.z, r.final.z);
  EXPECT_EQ(v.x, r.final.vx);
  EXPECT_EQ(v.y, r.final.vy);
  EXPECT_EQ(v.z, r.final.vz);
  EXPECT_EQ(read_doubles(file.get(), "/time").back(), r.final.t);
  // and the cube did move, so this is not the first frame again
  EXPECT_NE(p.z, r.initial.z);
}

TEST(TrajectoryWriter, TensionIsPositiveStretchedAndNegativeCompressed) {
  const fs::path dir = scratch_dir();
  for (const double length : {0.12, 0.08}) {
    const Recorded r = record(pair_spec(length), 1, dir / "pair.h5");
    const H5Id file = open_file(r.h5);
    const auto tension = read_doubles(file.get(), "/tension");
    ASSERT_EQ(tension.size(), 3u);  // 3 frames x 1 spring
    const double expected = 500.0 * (length - 0.1);
    EXPECT_NEAR(tension[0], expected, 1e-9) << "length " << length;
    if (length > 0.1) {
      EXPECT_GT(tension[0], 0.0);
    } else {
      EXPECT_LT(tension[0], 0.0);
    }
  }
}

TEST(TrajectoryWriter, TensionFollowsTheBreathingRestLengthAtTheFrameTime) {
  ModelSpec spec = pair_spec(0.1);
  spec.springs[0].amplitude = 0.2;
  spec.sim.omega = 50.0;
  spec.sim.duration = 0.01;
  const Recorded r = record(spec, 10, scratch_dir() / "pair.h5");
  const H5Id file = open_file(r.h5);
  const auto tension = read_doubles(file.get(), "/tension");
  const auto positions = read_doubles(file.get(), "/positions");
  const auto time = read_doubles(file.get(), "/time");
  ASSERT_EQ(tension.size(), time.size());
  for (std::size_t f = 0; f < time.size(); ++f) {
    const Frame p = frame_of(positions, f, 2);
    const double length = std::hypot(p.x[1] - p.x[0], p.y[1] - p.y[0], p.z[1] - p.z[0]);
    const double expected = 500.0 * (length - r.model.rest_length(0, time[f]));
    EXPECT_NEAR(tension[f], expected, 1e-9) << "frame " << f;
  }
}

TEST(TrajectoryWriter, EnergyDatasetsAreTheLedgerSamples) {
  const Recorded r = record(cube_spec(0.05), 5, scratch_dir() / "run.h5");
  const H5Id file = open_file(r.h5);
  std::vector<std::vector<double>> stored;
  for (const char* name : kEnergyNames) stored.push_back(read_doubles(file.get(), name));
  ASSERT_EQ(r.samples.size(), r.result.steps / 5 + 1);
  for (const auto& series : stored) ASSERT_EQ(series.size(), r.samples.size());
  for (std::size_t f = 0; f < r.samples.size(); ++f) {
    const LedgerSample& s = r.samples[f];
    EXPECT_EQ(stored[0][f], s.terms.kinetic);
    EXPECT_EQ(stored[1][f], s.terms.gravity);
    EXPECT_EQ(stored[2][f], s.terms.spring);
    EXPECT_EQ(stored[3][f], s.terms.ground);
    EXPECT_EQ(stored[4][f], s.dissipated);
    EXPECT_EQ(stored[5][f], s.actuation);
  }
  const EnergyTerms initial = energy_terms(r.model, r.initial);
  EXPECT_EQ(stored[0][0], initial.kinetic);
  EXPECT_GT(initial.kinetic, 0.0);
  EXPECT_EQ(stored[1][0], initial.gravity);
  // the run's own terms moved, so the datasets are not a constant
  EXPECT_GT(stored[4].back(), 0.0);
  EXPECT_NE(stored[5].back(), 0.0);
}

TEST(TrajectoryWriter, AttributesDescribeTheRun) {
  const std::string scene = "[simulation]\ndt = 1e-4  # \"quoted\" & <tagged>\n";
  ModelSpec spec = cube_spec(0.01);
  spec.sim.integrator = Integrator::rk4;
  spec.sim.drag = 0.25;
  spec.ground.mu_s = 0.7;
  spec.ground.mu_k = 0.5;
  const Recorded r = record(spec, 4, scratch_dir() / "run.h5", scene);
  const H5Id file = open_file(r.h5);
  const hid_t root = file.get();
  EXPECT_EQ(read_string_attribute(root, "format"), "springbok-trajectory");
  EXPECT_EQ(read_integer_attribute(root, "format_version"), 1);
  EXPECT_EQ(read_string_attribute(root, "scene"), scene);
  EXPECT_EQ(read_string_attribute(root, "scene_source"), "test scene");
  EXPECT_EQ(read_string_attribute(root, "integrator"),
            std::string(integrator_name(Integrator::rk4)));
  EXPECT_EQ(read_double_attribute(root, "dt"), std::vector<double>{1e-4});
  EXPECT_EQ(read_double_attribute(root, "duration"), std::vector<double>{0.01});
  EXPECT_EQ(read_double_attribute(root, "omega"), std::vector<double>{spec.sim.omega});
  EXPECT_EQ(read_double_attribute(root, "gravity"), (std::vector<double>{0.0, 0.0, -9.81}));
  EXPECT_EQ(read_double_attribute(root, "damping"), std::vector<double>{0.9999});
  EXPECT_EQ(read_double_attribute(root, "drag"), std::vector<double>{0.25});
  EXPECT_EQ(read_integer_attribute(root, "ground_enabled"), 1);
  EXPECT_EQ(read_double_attribute(root, "ground_stiffness"),
            std::vector<double>{spec.ground.stiffness});
  EXPECT_EQ(read_double_attribute(root, "mu_s"), std::vector<double>{0.7});
  EXPECT_EQ(read_double_attribute(root, "mu_k"), std::vector<double>{0.5});
  EXPECT_EQ(read_string_attribute(root, "friction_normal"), "applied");
  EXPECT_EQ(read_integer_attribute(root, "every"), 4);

  H5Id positions(H5Dopen2(root, "/positions", H5P_DEFAULT), H5Dclose);
  EXPECT_EQ(read_string_attribute(positions.get(), "units"), "m");
}

TEST(TrajectoryWriter, SceneTextLargerThanAnObjectHeaderRoundTrips) {
  std::string scene;
  for (int i = 0; scene.size() < 300000; ++i)
    scene += "[[springs]]\na = " + std::to_string(i) + "\nb = " + std::to_string(i + 1) + "\n";
  const Recorded r = record(pair_spec(0.1), 1, scratch_dir() / "run.h5", scene);
  const H5Id file = open_file(r.h5);
  EXPECT_EQ(read_string_attribute(file.get(), "scene"), scene);
}

TEST(TrajectoryWriter, ChunksHoldWholeFramesOfSensibleSize) {
  const fs::path dir = scratch_dir();
  // a cube (small frames) and a lattice whose frames exceed a megabyte
  ModelSpec big;
  LatticeParams lattice;
  lattice.cells = {35, 35, 35};
  add_lattice(big, lattice);
  for (const ModelSpec& spec : {cube_spec(10.0), big}) {
    const Model model = build_model(spec);
    const fs::path h5 = dir / "chunks.h5";
    TrajectoryWriter(h5.string(), model, {"", "", 1}).close();
    const H5Id file = open_file(h5);
    for (const char* name : {"/time", "/positions", "/velocities", "/tension", "/energy/kinetic"}) {
      H5Id dataset(H5Dopen2(file.get(), name, H5P_DEFAULT), H5Dclose);
      H5Id properties(H5Dget_create_plist(dataset.get()), H5Pclose);
      ASSERT_EQ(H5Pget_layout(properties.get()), H5D_CHUNKED) << name;
      hsize_t chunk[3] = {0, 0, 0};
      const int rank = H5Pget_chunk(properties.get(), 3, chunk);
      hsize_t bytes = sizeof(double);
      for (int d = 0; d < rank; ++d) bytes *= chunk[d];
      EXPECT_GE(bytes, 64u << 10) << name << " of " << model.n_masses << " masses";
      EXPECT_LE(bytes, 1u << 20) << name << " of " << model.n_masses << " masses";
      if (rank == 3) {
        EXPECT_EQ(chunk[2], 3u);
      }
    }
  }
}

TEST(TrajectoryWriter, ShortRunGetsChunksNoLargerThanItself) {
  // 100 steps framed every 10: 11 frames
  const Recorded r = record(cube_spec(0.01), 10, scratch_dir() / "run.h5");
  const H5Id file = open_file(r.h5);
  for (const char* name : {"/time", "/positions", "/energy/ground"}) {
    H5Id dataset(H5Dopen2(file.get(), name, H5P_DEFAULT), H5Dclose);
    H5Id properties(H5Dget_create_plist(dataset.get()), H5Pclose);
    hsize_t chunk[3] = {0, 0, 0};
    H5Pget_chunk(properties.get(), 3, chunk);
    EXPECT_EQ(chunk[0], 11u) << name;
  }
  EXPECT_EQ(dims_of(file.get(), "/time"), std::vector<hsize_t>{11});
}

TEST(TrajectoryWriter, ModelWithoutSpringsIsWritten) {
  ModelSpec spec;
  spec.sim.duration = 1e-3;
  spec.masses.resize(1);
  const Recorded r = record(spec, 2, scratch_dir() / "one.h5");
  const H5Id file = open_file(r.h5);
  EXPECT_EQ(dims_of(file.get(), "/tension"), (std::vector<hsize_t>{6, 0}));
  EXPECT_EQ(dims_of(file.get(), "/springs"), (std::vector<hsize_t>{0, 2}));
  EXPECT_EQ(dims_of(file.get(), "/positions"), (std::vector<hsize_t>{6, 1, 3}));
  EXPECT_EQ(read_doubles(file.get(), "/positions").back(), r.final.z[0]);
  EXPECT_EQ(read_doubles(file.get(), frame_view_path("positions", 5).c_str()).back(), r.final.z[0]);
  EXPECT_TRUE(dims_of(file.get(), frame_view_path("tension", 0).c_str()).empty());
  EXPECT_EQ(read_text(fs::path(r.h5).replace_extension(".xdmf")).find("tension"), std::string::npos);
}

TEST(TrajectoryWriter, XdmfSidecarHasOneGridPerFrameReferencingTheFileByName) {
  const std::uint64_t every = 50;
  const fs::path dir = scratch_dir();
  const Recorded r = record(cube_spec(0.1), every, dir / "run.h5");
  const std::size_t frames = r.result.steps / every + 1;
  const fs::path xdmf = dir / "run.xdmf";
  ASSERT_TRUE(fs::exists(xdmf));
  EXPECT_FALSE(fs::exists(dir / "run.xdmf.tmp"));
  const std::string text = read_text(xdmf);

  EXPECT_NE(text.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(text.find(">run.h5:/springs<"), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Polyline\""), std::string::npos);
  EXPECT_NE(text.find("NodesPerElement=\"2\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"tension\" AttributeType=\"Scalar\" Center=\"Cell\""),
            std::string::npos);
  // relative: the directory is nowhere in it
  EXPECT_EQ(text.find(dir.string()), std::string::npos);

  const std::regex grid("<Grid [^>]*GridType=\"Uniform\"");
  EXPECT_EQ(static_cast<std::size_t>(std::distance(
                std::sregex_iterator(text.begin(), text.end(), grid), std::sregex_iterator())),
            frames);
  const std::regex time("<Time Value=\"([^\"]+)\"");
  std::vector<double> times;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), time); it != std::sregex_iterator();
       ++it)
    times.push_back(std::stod((*it)[1].str()));
  ASSERT_EQ(times.size(), frames);
  for (std::size_t f = 1; f < times.size(); ++f) EXPECT_GT(times[f], times[f - 1]);
  EXPECT_EQ(times.front(), 0.0);

  // each frame names its own views, which hold that frame of the series
  const std::string last = std::to_string(frames - 1);
  for (const char* series : {"positions", "velocities", "tension"}) {
    EXPECT_NE(text.find(">run.h5:/frames/" + std::string(series) + "/0<"), std::string::npos);
    EXPECT_NE(text.find(">run.h5:/frames/" + std::string(series) + "/" + last + "<"),
              std::string::npos);
  }
  // the positions twice a frame: as the points and as an attribute
  EXPECT_NE(text.find("<Attribute Name=\"position\" AttributeType=\"Vector\" Center=\"Node\">\n"
                      "          <DataItem Dimensions=\"8 3\" NumberType=\"Float\" "
                      "Precision=\"8\" Format=\"HDF\">run.h5:/frames/positions/" + last + "<"),
            std::string::npos);
  EXPECT_EQ(text.find("|"), std::string::npos);
}

TEST(TrajectoryWriter, FrameViewsHoldTheirFrameOfEachSeries) {
  const fs::path dir = scratch_dir();
  const Recorded r = record(cube_spec(0.1), 10, dir / "run.h5");
  const std::size_t frames = r.result.steps / 10 + 1;
  const H5Id file = open_file(r.h5);
  const std::vector<std::pair<const char*, std::size_t>> series{
      {"positions", 8 * 3}, {"velocities", 8 * 3}, {"tension", 28}};
  for (const auto& [name, values] : series) {
    const std::vector<double> all = read_doubles(file.get(), (std::string("/") + name).c_str());
    ASSERT_EQ(all.size(), frames * values) << name;
    for (const std::size_t f : {std::size_t{0}, frames / 2, frames - 1}) {
      const std::string view = frame_view_path(name, f);
      const std::vector<double> one = read_doubles(file.get(), view.c_str());
      EXPECT_EQ(one, std::vector<double>(all.begin() + f * values, all.begin() + (f + 1) * values))
          << view;
    }
    EXPECT_TRUE(dims_of(file.get(), frame_view_path(name, frames).c_str()).empty()) << name;
  }
  EXPECT_EQ(dims_of(file.get(), frame_view_path("positions", 0).c_str()),
            (std::vector<hsize_t>{8, 3}));
}

TEST(TrajectoryWriter, WithoutTheSidecarThereAreNoViews) {
  const fs::path dir = scratch_dir();
  const ModelSpec spec = cube_spec(0.01);
  const Model model = build_model(spec);
  TrajectoryInfo info;
  info.xdmf = false;
  {
    TrajectoryWriter writer((dir / "run.h5").string(), model, info);
    EXPECT_TRUE(writer.xdmf_path().empty());
    writer.on_frame(model, initial_state(spec), {});
  }
  EXPECT_FALSE(fs::exists(dir / "run.xdmf"));
  const H5Id file = open_file(dir / "run.h5");
  EXPECT_EQ(dims_of(file.get(), "/positions"), (std::vector<hsize_t>{1, 8, 3}));
  EXPECT_LT(H5Lexists(file.get(), "/frames", H5P_DEFAULT), 1);
}

TEST(TrajectoryWriter, XdmfPathReplacesTheExtension) {
  EXPECT_EQ(xdmf_path_for("run.h5"), "run.xdmf");
  EXPECT_EQ(xdmf_path_for("out/walk.hdf5"), "out/walk.xdmf");
  EXPECT_EQ(xdmf_path_for("out/trajectory"), "out/trajectory.xdmf");
  EXPECT_EQ(xdmf_path_for("odd.xdmf"), "odd.xdmf.xdmf");
}

TEST(TrajectoryWriter, UnwritablePathThrowsNamingIt) {
  const Model model = build_model(cube_spec(0.01));
  const std::string path = "/nonexistent/dir/x.h5";
  try {
    TrajectoryWriter writer(path, model, {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(TrajectoryWriter, CloseIsIdempotentAndLaterFramesAreRefused) {
  const fs::path h5 = scratch_dir() / "run.h5";
  const ModelSpec spec = cube_spec(0.01);
  const Model model = build_model(spec);
  const State state = initial_state(spec);
  TrajectoryWriter writer(h5.string(), model, {});
  writer.on_frame(model, state, {});
  EXPECT_EQ(writer.frames(), 1u);
  writer.close();
  writer.close();
  EXPECT_THROW(writer.on_frame(model, state, {}), std::logic_error);
  const H5Id file = open_file(h5);
  EXPECT_EQ(dims_of(file.get(), "/time"), std::vector<hsize_t>{1});
}

TEST(TrajectoryWriter, FlushedFramesAreOnDiskWhileTheWriterIsOpen) {
  const fs::path dir = scratch_dir();
  const ModelSpec spec = cube_spec(0.01);
  const Model model = build_model(spec);
  State state = initial_state(spec);
  TrajectoryWriter writer((dir / "run.h5").string(), model, {});
  for (int f = 0; f < 10; ++f) {
    writer.on_frame(model, state, {});
    state.t += 1.0;
  }
  writer.flush();
  // the bytes on disk now, as a crash would leave them
  fs::copy_file(dir / "run.h5", dir / "snapshot.h5");
  const H5Id file = open_file(dir / "snapshot.h5");
  ASSERT_GE(file.get(), 0);
  const auto time = read_doubles(file.get(), "/time");
  ASSERT_EQ(time.size(), 10u);
  EXPECT_EQ(time.back(), 9.0);
  EXPECT_EQ(dims_of(file.get(), "/positions"), (std::vector<hsize_t>{10, 8, 3}));
}

// The child records a run and dies without closing the writer; what the periodic
// flushes wrote must still read back consistently.
TEST(TrajectoryWriterDeathTest, PeriodicFlushesSurviveAProcessThatDies) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path dir = fs::path(SPRINGBOK_BINARY_DIR) / "trajectory_writer_test" / "abnormal_end";
  const fs::path h5 = dir / "run.h5";
  const ModelSpec spec = cube_spec(0.02);  // 200 steps: 201 frames
  if (!::testing::internal::InDeathTestChild()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  EXPECT_EXIT(
      {
        const Model model = build_model(spec);
        State state = initial_state(spec);
        auto* writer = new TrajectoryWriter(h5.string(), model, {"", "", 1});  // never closed
        RunOptions options;
        options.frame_every = 1;
        options.observer = writer;
        run(model, state, options);
        std::_Exit(3);
      },
      ::testing::ExitedWithCode(3), "");

  ASSERT_TRUE(fs::exists(h5));
  EXPECT_FALSE(fs::exists(dir / "run.xdmf"));  // only close() writes it
  const H5Id file = open_file(h5);
  ASSERT_GE(file.get(), 0);
  const auto time = read_doubles(file.get(), "/time");
  // flushed every 64 frames at least; the last partial batch may be lost
  EXPECT_GE(time.size(), 192u);
  EXPECT_LE(time.size(), 201u);
  for (std::size_t f = 0; f < time.size(); ++f) EXPECT_NEAR(time[f], f * 1e-4, 1e-12);
  const hsize_t frames = time.size();
  EXPECT_EQ(dims_of(file.get(), "/positions"), (std::vector<hsize_t>{frames, 8, 3}));
  EXPECT_EQ(dims_of(file.get(), "/tension"), (std::vector<hsize_t>{frames, 28}));
  for (const char* name : kEnergyNames)
    EXPECT_EQ(read_doubles(file.get(), name).size(), frames) << name;
  const State initial = initial_state(spec);
  EXPECT_EQ(frame_of(read_doubles(file.get(), "/positions"), 0, 8).x, initial.x);
  // the views of every frame on disk came with it
  EXPECT_EQ(dims_of(file.get(), frame_view_path("tension", frames - 1).c_str()),
            std::vector<hsize_t>{28});
  EXPECT_TRUE(dims_of(file.get(), frame_view_path("tension", frames).c_str()).empty());
}

TEST(TrajectoryWriter, DivergedRunKeepsTheFramesBeforeIt) {
  const fs::path dir = scratch_dir();
  const ModelSpec spec = cube_spec(0.05);
  const Model model = build_model(spec);
  State state = initial_state(spec);
  std::uint64_t frames = 0;
  RunResult result;
  {
    TrajectoryWriter writer((dir / "run.h5").string(), model, {});
    RunOptions options;
    options.frame_every = 3;
    options.observer = &writer;
    options.max_speed = 0.7;  // the falling cube passes this before it lands
    result = run(model, state, options);
    frames = writer.frames();
  }  // the destructor closes
  ASSERT_EQ(result.status, RunStatus::diverged);
  // the initial frame and those of the steps before the caught one
  EXPECT_GT(result.steps, 30u);
  EXPECT_EQ(frames, 1 + (result.steps - 1) / 3);
  const H5Id file = open_file(dir / "run.h5");
  EXPECT_EQ(read_doubles(file.get(), "/time").size(), frames);
  const std::string text = read_text(dir / "run.xdmf");
  const std::regex grid("<Grid [^>]*GridType=\"Uniform\"");
  EXPECT_EQ(static_cast<std::uint64_t>(std::distance(
                std::sregex_iterator(text.begin(), text.end(), grid), std::sregex_iterator())),
            frames);
}

}  // namespace
}  // namespace springbok
