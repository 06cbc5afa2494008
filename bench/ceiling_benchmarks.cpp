// Upper bounds for a spring-mass step on this CPU, 1 thread, each doing strictly
// less than a row of the table:
//   ceiling/sqrt_div, ceiling/spring_force   the arithmetic of one spring on
//       contiguous arrays, no index loads, no mass pass;
//   ceiling/recipe, ceiling/recipe_pairs     a whole step of the textbook design
//       with nothing to model (no gravity, ground, friction, breathing, damping
//       or divergence check);
//   ceiling/recipe_lanes                     the same with two robots of one
//       shape in the two lanes of every register.
#include "bench/ceiling_benchmarks.hpp"

#include <benchmark/benchmark.h>
#include <emmintrin.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "bench/benchmark_counters.hpp"
#include "core/gather.hpp"
#include "core/model.hpp"
#include "core/spring_pairs.hpp"
#include "core/state.hpp"

namespace springbok::bench {

namespace {

// The floating-point core of a spring evaluation on contiguous arrays (no gathers,
// no mass pass): L = |d|, f = k (L - L0) / L, F = f d. An upper bound for the spring
// pass on this CPU.
void register_ceiling(const std::string& name, std::size_t n, bool with_force) {
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    std::vector<double> dx(n), dy(n), dz(n), k(n, 1e4), l0(n, 0.1), fx(n), fy(n), fz(n);
    SplitMix64 rng(7);
    for (std::size_t i = 0; i < n; ++i) {
      dx[i] = rng.uniform(0.05, 0.15);
      dy[i] = rng.uniform(-0.1, 0.1);
      dz[i] = rng.uniform(-0.1, 0.1);
    }
    for (auto _ : st) {
      const double *__restrict px = dx.data(), *__restrict py = dy.data(), *__restrict pz = dz.data();
      const double *__restrict pk = k.data(), *__restrict pl = l0.data();
      double *__restrict ox = fx.data(), *__restrict oy = fy.data(), *__restrict oz = fz.data();
      if (with_force) {
        for (std::size_t i = 0; i < n; ++i) {
          const double len = std::sqrt(px[i] * px[i] + py[i] * py[i] + pz[i] * pz[i]);
          const double f = pk[i] * (len - pl[i]) / len;
          ox[i] = f * px[i];
          oy[i] = f * py[i];
          oz[i] = f * pz[i];
        }
      } else {
        for (std::size_t i = 0; i < n; ++i)
          ox[i] = pk[i] / std::sqrt(px[i] * px[i] + py[i] * py[i] + pz[i] * pz[i]);
      }
      benchmark::DoNotOptimize(fx.data());
      benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n));
    st.counters["springs"] = static_cast<double>(n);
  })->UseRealTime();
}

// The recipe with nothing to model: structure of arrays, a force pass per
// spring (`#pragma omp simd`, or the 2-wide pairs of core/spring_pairs.hpp), a
// gather per mass through its CSR list, then v += dt F/m, x += dt v. No gravity,
// ground, friction, breathing, damping or divergence check: strictly less work
// than a row of the table, on the model springbok builds. An upper bound for the
// 1-thread rows of that design on this CPU.
void register_recipe(const std::string& name, const ModelSpec& spec, bool pairs) {
  auto model = std::make_shared<const Model>(build_model(spec));
  auto initial = std::make_shared<const State>(initial_state(spec));
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    const Model& m = *model;
    State s = *initial;
    const std::size_t ns = m.n_springs, n = m.n_masses;
    std::vector<double> sfx(ns), sfy(ns), sfz(ns);
    const std::uint64_t steps = chunk_steps(ns);
    const double dt = m.sim.dt;
    const SpringSlots sl{m.slot_a.data(), m.slot_b.data(), m.slot_k.data(), m.slot_rest.data(),
                         m.slot_sin.data(), m.slot_cos.data(), m.slot_cable.data()};
    const std::size_t first_single = pairs ? 2 * m.n_spring_pairs : 0;
    for (auto _ : st) {
      for (std::uint64_t k = 0; k < steps; ++k) {
        double *__restrict x = s.x.data(), *__restrict y = s.y.data(), *__restrict z = s.z.data();
        double *__restrict fx = sfx.data(), *__restrict fy = sfy.data(), *__restrict fz = sfz.data();
        if (pairs)
          spring_pairs<false, false>(0, m.n_spring_pairs, sl, x, y, z, 0.0, 0.0, fx, fy, fz);
        const std::int32_t *__restrict a = sl.a, *__restrict b = sl.b;
        const double *__restrict kk = sl.k, *__restrict rest = sl.rest;
#pragma omp simd
        for (std::size_t i = first_single; i < ns; ++i) {
          const double dx = x[b[i]] - x[a[i]], dy = y[b[i]] - y[a[i]], dz = z[b[i]] - z[a[i]];
          const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double f = kk[i] * (len - rest[i]) / len;
          fx[i] = f * dx;
          fy[i] = f * dy;
          fz[i] = f * dz;
        }
        double *__restrict vx = s.vx.data(), *__restrict vy = s.vy.data(), *__restrict vz = s.vz.data();
        const double* __restrict inv_mass = m.inv_mass.data();
        for (std::size_t i = 0; i < n; ++i) {
          const Force3 f = gather_spring_forces(m, i, fx, fy, fz);
          vx[i] += dt * f.x * inv_mass[i];
          vy[i] += dt * f.y * inv_mass[i];
          vz[i] += dt * f.z * inv_mass[i];
          x[i] += dt * vx[i];
          y[i] += dt * vy[i];
          z[i] += dt * vz[i];
        }
      }
      benchmark::DoNotOptimize(s.x.data());
      benchmark::ClobberMemory();
    }
    set_counters(st, ns, n, 1, static_cast<double>(steps));
  })->UseRealTime()->Unit(benchmark::kMillisecond);
}

// The same recipe with two robots of the same shape in the two lanes of each
// SSE2 register (node i of robot r at [2 i + r]): one index load serves both.
void register_recipe_lanes(const std::string& name, const ModelSpec& spec) {
  auto model = std::make_shared<const Model>(build_model(spec));
  auto initial = std::make_shared<const State>(initial_state(spec));
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    const Model& m = *model;
    const std::size_t ns = m.n_springs, n = m.n_masses;
    std::vector<double> x(2 * n), y(2 * n), z(2 * n), vx(2 * n), vy(2 * n), vz(2 * n), im(2 * n);
    std::vector<double> k(2 * ns), rest(2 * ns), sfx(2 * ns), sfy(2 * ns), sfz(2 * ns);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t r = 0; r < 2; ++r) {
        x[2 * i + r] = initial->x[i];
        y[2 * i + r] = initial->y[i];
        z[2 * i + r] = initial->z[i];
        vx[2 * i + r] = initial->vx[i];
        vy[2 * i + r] = initial->vy[i];
        vz[2 * i + r] = initial->vz[i];
        im[2 * i + r] = m.inv_mass[i];
      }
    for (std::size_t i = 0; i < ns; ++i)
      for (std::size_t r = 0; r < 2; ++r) {
        k[2 * i + r] = m.slot_k[i];
        rest[2 * i + r] = m.slot_rest[i];
      }
    const std::uint64_t steps = chunk_steps(2 * ns);
    const __m128d dt = _mm_set1_pd(m.sim.dt);
    for (auto _ : st) {
      for (std::uint64_t step = 0; step < steps; ++step) {
        for (std::size_t i = 0; i < ns; ++i) {
          const std::size_t a = 2 * static_cast<std::size_t>(m.slot_a[i]),
                            b = 2 * static_cast<std::size_t>(m.slot_b[i]);
          const __m128d dx = _mm_sub_pd(_mm_loadu_pd(&x[b]), _mm_loadu_pd(&x[a]));
          const __m128d dy = _mm_sub_pd(_mm_loadu_pd(&y[b]), _mm_loadu_pd(&y[a]));
          const __m128d dz = _mm_sub_pd(_mm_loadu_pd(&z[b]), _mm_loadu_pd(&z[a]));
          const __m128d len = _mm_sqrt_pd(_mm_add_pd(
              _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
          const __m128d f = _mm_div_pd(
              _mm_mul_pd(_mm_loadu_pd(&k[2 * i]), _mm_sub_pd(len, _mm_loadu_pd(&rest[2 * i]))), len);
          _mm_storeu_pd(&sfx[2 * i], _mm_mul_pd(f, dx));
          _mm_storeu_pd(&sfy[2 * i], _mm_mul_pd(f, dy));
          _mm_storeu_pd(&sfz[2 * i], _mm_mul_pd(f, dz));
        }
        const std::int32_t* list = m.node_spring.data();
        for (std::size_t i = 0; i < n; ++i) {
          __m128d fx = _mm_setzero_pd(), fy = fx, fz = fx;
          for (std::int32_t j = m.node_spring_start[i]; j < m.node_spring_split[i]; ++j) {
            const std::size_t sl = 2 * static_cast<std::size_t>(list[j]);
            fx = _mm_add_pd(fx, _mm_loadu_pd(&sfx[sl]));
            fy = _mm_add_pd(fy, _mm_loadu_pd(&sfy[sl]));
            fz = _mm_add_pd(fz, _mm_loadu_pd(&sfz[sl]));
          }
          for (std::int32_t j = m.node_spring_split[i]; j < m.node_spring_start[i + 1]; ++j) {
            const std::size_t sl = 2 * static_cast<std::size_t>(list[j]);
            fx = _mm_sub_pd(fx, _mm_loadu_pd(&sfx[sl]));
            fy = _mm_sub_pd(fy, _mm_loadu_pd(&sfy[sl]));
            fz = _mm_sub_pd(fz, _mm_loadu_pd(&sfz[sl]));
          }
          const __m128d w = _mm_mul_pd(dt, _mm_loadu_pd(&im[2 * i]));
          const __m128d ux = _mm_add_pd(_mm_loadu_pd(&vx[2 * i]), _mm_mul_pd(w, fx));
          const __m128d uy = _mm_add_pd(_mm_loadu_pd(&vy[2 * i]), _mm_mul_pd(w, fy));
          const __m128d uz = _mm_add_pd(_mm_loadu_pd(&vz[2 * i]), _mm_mul_pd(w, fz));
          _mm_storeu_pd(&vx[2 * i], ux);
          _mm_storeu_pd(&vy[2 * i], uy);
          _mm_storeu_pd(&vz[2 * i], uz);
          _mm_storeu_pd(&x[2 * i], _mm_add_pd(_mm_loadu_pd(&x[2 * i]), _mm_mul_pd(dt, ux)));
          _mm_storeu_pd(&y[2 * i], _mm_add_pd(_mm_loadu_pd(&y[2 * i]), _mm_mul_pd(dt, uy)));
          _mm_storeu_pd(&z[2 * i], _mm_add_pd(_mm_loadu_pd(&z[2 * i]), _mm_mul_pd(dt, uz)));
        }
      }
      benchmark::DoNotOptimize(x.data());
      benchmark::ClobberMemory();
    }
    set_counters(st, 2 * ns, 2 * n, 1, static_cast<double>(steps));
  })->UseRealTime()->Unit(benchmark::kMillisecond);
}

}  // namespace

void register_ceilings(const ModelSpec& cube, const ModelSpec& lattice_3,
                       const ModelSpec& lattice_10) {
  register_ceiling("ceiling/sqrt_div/14230", 14230, false);
  register_ceiling("ceiling/spring_force/14230", 14230, true);
  register_recipe("ceiling/recipe/lattice_10", lattice_10, false);
  register_recipe("ceiling/recipe_pairs/lattice_10", lattice_10, true);
  register_recipe("ceiling/recipe_pairs/lattice_3", lattice_3, true);
  register_recipe("ceiling/recipe_pairs/single_cube", cube, true);
  register_recipe_lanes("ceiling/recipe_lanes/lattice_3", lattice_3);
  register_recipe_lanes("ceiling/recipe_lanes/single_cube", cube);
}

}  // namespace springbok::bench
