#include "bench/standard_report.hpp"

#include <chrono>
#include <cstdio>
#include <string>

#include "bench/bench_scenes.hpp"
#include "bench/busy_core.hpp"
#include "core/model.hpp"
#include "core/state.hpp"

namespace springbok::bench {

namespace {

constexpr double M = 1e6;

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string name_of(SimdTarget t) { return std::string(simd_target_name(t)); }

std::size_t masses_of(const std::vector<ModelSpec>& specs) {
  std::size_t n = 0;
  for (const ModelSpec& s : specs) n += s.masses.size();
  return n;
}

// The scenes every table measures, and the naive scene each compares with.
struct Scenes {
  ModelSpec cube = single_cube(), l3 = lattice_3(), l10 = lattice_10(), l20 = lattice_20();
  std::vector<ModelSpec> same_shape = batch_3(64), morphologies = bench::morphologies(3, 64);
  std::vector<ModelSpec> morphologies_6 = bench::morphologies(6, 64);
};

// A row's ratio to the naive baseline comes from naive trials run in turn with
// its own (the machine's speed drifts between a report's sections).
TableRow row(std::string scene, std::size_t springs, std::size_t masses, std::size_t models,
             const Measurement& one, const Measurement* two, const Measurement* naive) {
  TableRow t;
  t.scene = std::move(scene);
  t.springs = springs;
  t.masses = masses;
  t.models = models;
  t.one_thread = one;
  if (two) {
    t.two_threads = *two;
    t.speedup = one.median > 0.0 ? two->median / one.median : 0.0;
  }
  if (naive && naive->median > 0.0) {
    t.naive_scene = naive->name;
    t.vs_naive = one.median / naive->median;
  }
  return t;
}

TargetTable measure_target(SimdTarget t, const Scenes& s, const MeasureOptions& o) {
  const RunSetup one{t, 1}, two{t, 2};
  const BatchSetup batch_one{t, 1}, batch_two{t, 2};
  const auto m = measure_interleaved(
      {springbok_run("single cube", s.cube, one), springbok_run("3x3x3 lattice", s.l3, one),
       springbok_run("10x10x10 lattice, 1 thread", s.l10, one),
       springbok_run("10x10x10 lattice, 2 threads", s.l10, two),
       springbok_run("20x20x20 lattice, 1 thread", s.l20, one),
       springbok_run("20x20x20 lattice, 2 threads", s.l20, two),
       springbok_batch("same shape, 1 thread", s.same_shape, batch_one),
       springbok_batch("same shape, 2 threads", s.same_shape, batch_two),
       springbok_batch("morphologies, 1 thread", s.morphologies, batch_one),
       springbok_batch("morphologies, 2 threads", s.morphologies, batch_two),
       springbok_batch("6x6x6 morphologies, 1 thread", s.morphologies_6, batch_one),
       springbok_batch("6x6x6 morphologies, 2 threads", s.morphologies_6, batch_two),
       naive_run("single cube", s.cube), naive_run("3x3x3 lattice", s.l3),
       naive_run("10x10x10 lattice", s.l10)},
      o);
  const Measurement *naive_cube = &m[12], *naive_l3 = &m[13], *naive_l10 = &m[14];
  TargetTable table;
  table.simd = t;
  table.lanes = simd_target_lanes(t);
  table.rows.push_back(row("single cube", m[0].springs, s.cube.masses.size(), 1, m[0], nullptr, naive_cube));
  table.rows.push_back(row("3x3x3 lattice", m[1].springs, s.l3.masses.size(), 1, m[1], nullptr, naive_l3));
  table.rows.push_back(row("10x10x10 lattice", m[2].springs, s.l10.masses.size(), 1, m[2], &m[3], naive_l10));
  table.rows.push_back(row("20x20x20 lattice", m[4].springs, s.l20.masses.size(), 1, m[4], &m[5], nullptr));
  table.rows.push_back(row("batch of 64 same-shape 3x3x3 robots", m[6].springs, masses_of(s.same_shape),
                           s.same_shape.size(), m[6], &m[7], naive_l3));
  table.rows.push_back(row("batch of 64 morphologies of one 3x3x3 grid", m[8].springs,
                           masses_of(s.morphologies), s.morphologies.size(), m[8], &m[9], naive_l3));
  table.rows.push_back(row("batch of 64 morphologies of one 6x6x6 grid", m[10].springs,
                           masses_of(s.morphologies_6), s.morphologies_6.size(), m[10], &m[11], nullptr));
  return table;
}

// The same-shape batch at every narrower width, and with no robots side by side.
std::vector<LaneRow> measure_lanes(SimdTarget t, const Scenes& s, const MeasureOptions& o) {
  std::vector<Contender> c;
  std::vector<std::size_t> widths;
  for (std::size_t w = 1; w < simd_target_lanes(t); w *= 2) {
    widths.push_back(w);
    c.push_back(springbok_batch("same shape, " + std::to_string(w) + " lanes", s.same_shape,
                                BatchSetup{t, 1, w}));
  }
  const auto m = measure_interleaved(c, o);
  std::vector<LaneRow> rows;
  for (std::size_t i = 0; i < m.size(); ++i)
    rows.push_back({t, "batch of 64 same-shape 3x3x3 robots", widths[i], m[i]});
  return rows;
}

std::vector<LedgerRow> measure_ledger(SimdTarget t, const Scenes& s, const MeasureOptions& o) {
  const auto m = measure_interleaved(
      {springbok_run("3x3x3 lattice, ledger", s.l3, {t, 1, true}), springbok_run("3x3x3 lattice", s.l3, {t, 1}),
       naive_run("3x3x3 lattice", s.l3), springbok_run("10x10x10 lattice, ledger", s.l10, {t, 1, true}),
       springbok_run("10x10x10 lattice", s.l10, {t, 1}), naive_run("10x10x10 lattice", s.l10)},
      o);
  std::vector<LedgerRow> rows;
  const std::string scenes[2] = {"3x3x3 lattice", "10x10x10 lattice"};
  for (std::size_t k = 0; k < 2; ++k) {
    LedgerRow l;
    l.scene = scenes[k];
    l.with_ledger = m[3 * k];
    l.without = m[3 * k + 1];
    l.cost = l.with_ledger.median > 0.0 ? l.without.median / l.with_ledger.median - 1.0 : 0.0;
    if (m[3 * k + 2].median > 0.0) l.vs_naive = l.with_ledger.median / m[3 * k + 2].median;
    rows.push_back(l);
  }
  return rows;
}

std::vector<FeatureCost> measure_features(SimdTarget t, const Scenes& s, const MeasureOptions& o) {
  std::vector<Contender> c;
  for (Variant v : kVariants)
    c.push_back(springbok_run("10x10x10 " + variant_name(v), apply_variant(s.l10, v), {t, 1}));
  const auto m = measure_interleaved(c, o);
  std::vector<FeatureCost> out;
  for (std::size_t k = 0; k < m.size(); ++k) {
    FeatureCost f;
    f.variant = variant_name(kVariants[k]);
    f.description = variant_description(kVariants[k]);
    f.springs = m[k].springs;
    f.measurement = m[k];
    f.rate_vs_all_on = m[0].median > 0.0 ? m[k].median / m[0].median : 0.0;
    f.time_vs_all_on = m[k].median > 0.0 ? m[0].median / m[k].median : 0.0;
    out.push_back(f);
  }
  return out;
}

std::vector<LoadRow> measure_under_load(SimdTarget t, const Scenes& s, MeasureOptions o, bool& started) {
  const BusyCore busy(0);
  started = busy.running();
  if (!started) return {};
  o.target_trial_s = 2.5 * o.target_trial_s;  // long enough for the default to settle
  const auto m = measure_interleaved({springbok_run("10x10x10, default threads", s.l10, {t, 0}),
                                      springbok_run("10x10x10, 1 thread", s.l10, {t, 1}),
                                      springbok_run("10x10x10, 2 threads", s.l10, {t, 2})},
                                     o);
  return {{"default", m[0]}, {"1", m[1]}, {"2", m[2]}};
}

const TableRow* find_row(const Report& r, SimdTarget t, const std::string& scene) {
  for (const TargetTable& table : r.tables)
    if (table.simd == t)
      for (const TableRow& row : table.rows)
        if (row.scene == scene) return &row;
  return nullptr;
}

std::string rate(double v) { return fmt("%.0f M/s", v / M); }

void add_goals(Report& r) {
  const std::string avx512_absent = "not on this CPU: it has no AVX-512";
  // batch of same-shape robots on AVX-512
  {
    Goal g{"batch of 64 same-shape 3x3x3 robots, 1 thread, AVX-512", "", ">= 800 M/s (floor 500), >= 10x naive", ""};
    if (const TableRow* row = find_row(r, SimdTarget::avx512, "batch of 64 same-shape 3x3x3 robots")) {
      g.measured = rate(row->one_thread.median) + ", " + fmt("%.1fx naive", row->vs_naive);
      g.verdict = row->one_thread.median >= 800 * M && row->vs_naive >= 10 ? "met"
                  : row->one_thread.median >= 500 * M                      ? "floor met, goal missed"
                                                                           : "missed";
    } else {
      g.verdict = avx512_absent;
    }
    r.goals.push_back(g);
  }
  // AVX2: the better of 2 and 4 lanes
  {
    Goal g{"batch of 64 same-shape 3x3x3 robots, 1 thread, AVX2", "", "the better of 2 and 4 lanes", ""};
    const TableRow* four = find_row(r, SimdTarget::avx2, "batch of 64 same-shape 3x3x3 robots");
    const LaneRow* two = nullptr;
    for (const LaneRow& l : r.lanes)
      if (l.simd == SimdTarget::avx2 && l.lanes == 2) two = &l;
    if (four && two) {
      const double a = two->one_thread.median, b = four->one_thread.median;
      g.measured = "2 lanes " + rate(a) + ", 4 lanes " + rate(b);
      g.verdict = b > 1.05 * a ? "4 lanes, " + fmt("%.2fx", b / a) + " of 2"
                               : "4 lanes buy nothing here (" + fmt("%.2fx", b / a) +
                                     "): this CPU runs 256-bit registers as two 128-bit halves";
    } else {
      g.verdict = "not on this CPU: it has no AVX2";
    }
    r.goals.push_back(g);
  }
  // different bodies at the same-shape batch's pace, on every target with lanes
  for (const TargetTable& table : r.tables) {
    if (table.lanes < 2) continue;
    const TableRow* same = find_row(r, table.simd, "batch of 64 same-shape 3x3x3 robots");
    const TableRow* different = find_row(r, table.simd, "batch of 64 morphologies of one 3x3x3 grid");
    if (!same || !different || same->one_thread.median <= 0.0) continue;
    const double share = different->one_thread.median / same->one_thread.median;
    r.goals.push_back({"batch of 64 morphologies of one 3x3x3 grid, 1 thread, " + name_of(table.simd),
                       rate(different->one_thread.median) + ", " + fmt("%.0f%%", 100.0 * share) +
                           " of the same-shape batch",
                       ">= 75% of the same-shape batch", share >= 0.75 ? "met" : "missed"});
  }
  // one 10x10x10 lattice on AVX-512
  {
    Goal g{"10x10x10 lattice, 1 thread, AVX-512", "", ">= 400 M/s", ""};
    if (const TableRow* row = find_row(r, SimdTarget::avx512, "10x10x10 lattice")) {
      g.measured = rate(row->one_thread.median);
      g.verdict = row->one_thread.median >= 400 * M ? "met" : "missed";
    } else {
      g.verdict = avx512_absent;
    }
    r.goals.push_back(g);
  }
  for (const LedgerRow& l : r.ledger) {
    if (l.scene == "3x3x3 lattice")
      r.goals.push_back({"simulate with its ledger, 3x3x3 lattice, " + name_of(r.simd),
                         rate(l.with_ledger.median) + ", " + fmt("%.1fx naive", l.vs_naive), ">= 3.3x naive",
                         l.vs_naive >= 3.3 ? "met" : "missed"});
    r.goals.push_back({"the ledger's cost, " + l.scene + ", " + name_of(r.simd),
                       fmt("%.0f%% of a step", 100 * l.cost), "<= 15%", l.cost <= 0.15 ? "met" : "missed"});
  }
  if (r.under_load.size() == 3) {
    const double dflt = r.under_load[0].measurement.median, one = r.under_load[1].measurement.median;
    r.goals.push_back({"10x10x10 lattice beside a busy core, default threads",
                       rate(dflt) + " against " + rate(one) + " on 1 thread", "not slower than 1 thread (within 5%, the trials' spread)",
                       dflt >= 0.95 * one ? "met" : "missed"});
  }
}

}  // namespace

Report standard_report(const StandardOptions& so) {
  const auto wall_start = std::chrono::steady_clock::now();
  Report r;
  r.date = utc_now();
  r.machine = this_machine();
  r.load_before = load_average_1min();
  r.simd = so.only ? *so.only : default_simd_target();
  MeasureOptions o;
  o.trials = so.trials > 0 ? so.trials : (so.quick ? 3 : 5);
  o.target_trial_s = so.quick ? 0.1 : 0.2;
  o.progress = so.progress;
  r.options = o;
  const auto say = [&](const std::string& s) {
    if (so.progress) so.progress(s);
  };
  const Scenes s;

  say("naive baseline: single cube, 3x3x3 and 10x10x10 lattices");
  r.naive = measure_interleaved({naive_run("single cube", s.cube), naive_run("3x3x3 lattice", s.l3),
                                 naive_run("10x10x10 lattice", s.l10)},
                                o);
  const std::vector<SimdTarget> targets = so.only ? std::vector<SimdTarget>{*so.only} : available_simd_targets();
  for (const SimdTarget t : targets) {
    say(name_of(t) + ": every scene, 1 and 2 threads");
    r.tables.push_back(measure_target(t, s, o));
    if (simd_target_lanes(t) > 1) {
      say(name_of(t) + ": the same-shape batch with fewer robots per register");
      const std::vector<LaneRow> lanes = measure_lanes(t, s, o);
      r.lanes.insert(r.lanes.end(), lanes.begin(), lanes.end());
    }
  }
  say(name_of(r.simd) + ": the energy ledger's cost");
  r.ledger = measure_ledger(r.simd, s, o);
  say(name_of(r.simd) + ": feature costs, 10x10x10 lattice");
  r.features = measure_features(r.simd, s, o);
  say(name_of(r.simd) + ": 10x10x10 lattice beside a process spinning on core 0");
  r.under_load = measure_under_load(r.simd, s, o, r.busy_core);

  for (const auto& [scene, spec] : {std::pair<std::string, const ModelSpec*>{"single cube", &s.cube},
                                    {"3x3x3 lattice", &s.l3},
                                    {"10x10x10 lattice", &s.l10},
                                    {"20x20x20 lattice", &s.l20}})
    r.memory.push_back({scene, footprint(build_model(*spec), initial_state(*spec))});
  add_goals(r);
  r.load_after = load_average_1min();
  r.total_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace springbok::bench
