#include "bench/throughput.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "bench/bench_scenes.hpp"
#include "bench/naive_baseline.hpp"
#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"

namespace springbok::bench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the whole process (every thread) [s].
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Whole steps: the trial duration is a multiple of dt (rounded down, at least 1).
double whole_steps(double sim_seconds, double dt) {
  const double steps = std::max(1.0, std::floor(sim_seconds / dt));
  return steps * dt;
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---------------------------------------------------------------------------
// contenders

Contender springbok_run(std::string name, const ModelSpec& spec, const RunSetup& setup) {
  struct Data {
    Model model;
    State initial;
    RunOptions options;
  };
  auto d = std::make_shared<Data>(Data{build_model(spec), initial_state(spec), {}});
  d->options.track_energy = setup.ledger;
  d->options.simd = setup.simd;
  d->options.threads = setup.threads;
  if (setup.threads > 1) d->options.parallel_min_springs = 0;
  Contender c;
  c.name = std::move(name);
  c.threads = setup.threads > 0 ? setup.threads : omp_get_max_threads();
  c.springs = d->model.n_springs;
  c.dt = d->model.sim.dt;
  c.trial = [d](double sim_seconds) {
    d->model.sim.duration = sim_seconds;
    State state = d->initial;  // copied outside the timed region
    const double cpu0 = process_cpu_s();
    const auto start = Clock::now();
    const RunResult r = run(d->model, state, d->options);
    TrialOutcome out;
    out.wall_s = seconds_since(start);
    out.cpu_s = process_cpu_s() - cpu0;
    out.spring_evals = static_cast<double>(r.steps) * static_cast<double>(d->model.n_springs);
    out.ok = r.status == RunStatus::ok;
    out.cause = r.cause;
    return out;
  };
  return c;
}

Contender springbok_batch(std::string name, const std::vector<ModelSpec>& specs, const BatchSetup& setup) {
  struct Data {
    std::vector<Model> models;
    std::vector<State> initial;
    BatchOptions options;
  };
  auto d = std::make_shared<Data>();
  Contender c;
  for (const auto& s : specs) {
    d->models.push_back(build_model(s));
    d->initial.push_back(initial_state(s));
    c.springs += d->models.back().n_springs;
  }
  if (d->models.empty()) throw std::invalid_argument("springbok_batch: no models");
  d->options.threads = std::max(1, setup.threads);
  d->options.simd = setup.simd;
  d->options.max_lanes = setup.lanes;
  d->options.share_lanes = setup.lanes != 1;
  c.threads = d->options.threads;
  c.name = std::move(name);
  c.dt = d->models.front().sim.dt;
  c.trial = [d](double sim_seconds) {
    for (auto& m : d->models) m.sim.duration = sim_seconds;
    const double cpu0 = process_cpu_s();
    const auto start = Clock::now();
    const std::vector<Evaluation> e = evaluate_batch(d->models, d->initial, d->options);
    TrialOutcome out;
    out.wall_s = seconds_since(start);
    out.cpu_s = process_cpu_s() - cpu0;
    for (std::size_t i = 0; i < e.size(); ++i) {
      out.spring_evals +=
          static_cast<double>(e[i].steps) * static_cast<double>(d->models[i].n_springs);
      if (e[i].lanes > 1) {
        out.side_by_side += 1.0;
        out.lane_fill += e[i].lane_fill;
      }
      if (e[i].status != RunStatus::ok && out.ok) {
        out.ok = false;
        out.cause = "robot " + std::to_string(i) + ": " + e[i].cause;
      }
    }
    if (out.side_by_side > 0) out.lane_fill /= out.side_by_side;
    out.side_by_side /= static_cast<double>(e.size());
    return out;
  };
  return c;
}

Contender naive_run(std::string name, const ModelSpec& spec) {
  auto initial = std::make_shared<const naive::Simulator>(spec);
  Contender c;
  c.name = std::move(name);
  c.springs = initial->n_springs();
  c.dt = spec.sim.dt;
  const double dt = spec.sim.dt;
  c.trial = [initial, dt](double sim_seconds) {
    naive::Simulator sim = *initial;  // copied outside the timed region
    const auto steps = static_cast<std::uint64_t>(std::llround(sim_seconds / dt));
    const double cpu0 = process_cpu_s();
    const auto start = Clock::now();
    sim.run_steps(steps);
    TrialOutcome out;
    out.wall_s = seconds_since(start);
    out.cpu_s = process_cpu_s() - cpu0;
    out.spring_evals = static_cast<double>(steps) * static_cast<double>(sim.n_springs());
    // the baseline has no divergence check of its own; a non-finite state is one
    for (const auto& m : sim.masses)
      if (!std::isfinite(m.p.x + m.p.y + m.p.z + m.v.x + m.v.y + m.v.z)) {
        out.ok = false;
        out.cause = "non-finite state";
        break;
      }
    return out;
  };
  return c;
}

// ---------------------------------------------------------------------------
// measurement

namespace {

// Simulated time for one trial of about target_s wall seconds; doubles as warm-up
// (page faults, OpenMP thread start, caches, frequency).
double calibrate(const Contender& c, double target_s) {
  double sim = whole_steps(20 * c.dt, c.dt);
  for (int round = 0; round < 30; ++round) {
    const TrialOutcome t = c.trial(sim);
    const double wall = std::max(t.wall_s, 1e-6);
    if (wall >= 0.25 * target_s) {
      // one more trial at the estimate, to measure it at full length
      double estimate = whole_steps(sim * target_s / wall, c.dt);
      const TrialOutcome check = c.trial(estimate);
      const double w2 = std::max(check.wall_s, 1e-6);
      if (w2 < 0.5 * target_s || w2 > 1.5 * target_s) estimate = whole_steps(estimate * target_s / w2, c.dt);
      return estimate;
    }
    sim = whole_steps(sim * std::min(100.0, 0.5 * target_s / wall), c.dt);
  }
  return sim;
}

}  // namespace

std::vector<Measurement> measure_interleaved(const std::vector<Contender>& contenders,
                                             const MeasureOptions& o) {
  const int trials = std::max(1, o.trials);
  std::vector<Measurement> out(contenders.size());
  for (std::size_t i = 0; i < contenders.size(); ++i) {
    if (o.progress) o.progress("calibrating " + contenders[i].name);
    out[i].name = contenders[i].name;
    out[i].springs = contenders[i].springs;
    out[i].threads = contenders[i].threads;
    out[i].sim_seconds = calibrate(contenders[i], o.target_trial_s);
  }
  for (int round = 0; round < trials; ++round) {
    if (o.progress) o.progress("trial " + std::to_string(round + 1) + "/" + std::to_string(trials));
    // the order rotates each round, so that no contender always runs just
    // after the same one (a 2-thread trial beside a busy core leaves the next
    // trial's thread on that core until the scheduler moves it)
    for (std::size_t k = 0; k < contenders.size(); ++k) {
      const std::size_t i = (k + static_cast<std::size_t>(round)) % contenders.size();
      // A trial far from the target length (the calibration ran while another
      // process held a core, say) is re-sized; one shorter than a quarter of the
      // target does not count, because a trial of a few steps times thread
      // wake-ups rather than throughput. At most 3 re-runs, then it counts anyway.
      TrialOutcome t = contenders[i].trial(out[i].sim_seconds);
      for (int redo = 0; redo < 4; ++redo) {
        const double wall = std::max(t.wall_s, 1e-6);
        const bool off = wall < 0.5 * o.target_trial_s || wall > 2.0 * o.target_trial_s;
        if (off)
          out[i].sim_seconds =
              whole_steps(out[i].sim_seconds * o.target_trial_s / wall, contenders[i].dt);
        if (wall >= 0.25 * o.target_trial_s || redo == 3) break;
        ++out[i].resized;
        t = contenders[i].trial(out[i].sim_seconds);
      }
      out[i].rates.push_back(t.wall_s > 0.0 ? t.spring_evals / t.wall_s : 0.0);
      out[i].side_by_side = t.side_by_side;
      out[i].lane_fill = t.lane_fill;
      out[i].wall_s.push_back(t.wall_s);
      out[i].cpu_share.push_back(
          t.wall_s > 0.0 ? t.cpu_s / (t.wall_s * contenders[i].threads) : 0.0);
      if (!t.ok && out[i].ok) {
        out[i].ok = false;
        out[i].cause = t.cause;
      }
    }
  }
  for (auto& m : out) {
    m.median = median(m.rates);
    m.cpu_share_median = median(m.cpu_share);
    m.min = *std::min_element(m.rates.begin(), m.rates.end());
    m.max = *std::max_element(m.rates.begin(), m.rates.end());
  }
  return out;
}

}  // namespace springbok::bench
