// The material-point API on path-like state sequences, measured side by side in one run:
//   cold Model::evaluate (returns an Evaluation, allocates), cold evaluate_point, warm
//   evaluate_point (one Workspace per material point), evaluate_batch (warm, 1 and 2 threads),
//   each for s alone and for s and J.
// Sequences: P material points, each on its own loading path of K small increments (visited
// step by step, all points per step, as a finite-element loop does); the workspaces start
// empty in every round. Two families: a biaxial path (κ = 0, χ = 0: the π-periodic kernels)
// and a general path (non-symmetric shear, curvature, fabric χ = 0.3).
// Every variant runs once per round, rounds interleaved; the median round is reported, timed
// in CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID: time spent descheduled by other
// load does not count) for the one-thread variants, in wall time for the two-thread batch
// (whose work is on two threads; it includes creating a thread per batch call).
//   bench_material [points] [steps] [rounds]
#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/batch.hpp"

namespace {

using Clock = std::chrono::steady_clock;
volatile double g_sink = 0;

struct Sequence {
  const char* name;
  gt::Model model;
  int P, K;
  std::vector<double> q;  // [(k * P + p) * 6 + i]: step k of point p
};

Sequence make(const char* name, const gt::ModelParams& prm, bool general, int P, int K, unsigned seed) {
  Sequence s{name, gt::Model(prm), P, K, {}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<std::array<double, 6>> end(P);
  for (auto& e : end) {
    e = {1.5e-3 * (1 + 0.2 * U(rng)), 0, 0, -4e-3 * (1 + 0.2 * U(rng)), 0, 0};
    if (general) {
      e[1] = 1.5e-3 * U(rng), e[2] = 1.5e-3 * U(rng);
      e[4] = 0.3 * U(rng), e[5] = 0.3 * U(rng);
    }
  }
  s.q.resize(static_cast<size_t>(K) * P * 6);
  for (int k = 0; k < K; ++k)
    for (int p = 0; p < P; ++p)
      for (int i = 0; i < 6; ++i) s.q[(static_cast<size_t>(k) * P + p) * 6 + i] = end[p][i] * (k + 1) / K;
  return s;
}

struct Variant {
  std::string name;
  std::function<void(const Sequence&)> run;
  bool wall = false;       // timed in wall time (else CPU time of this thread)
  std::vector<double> us;  // µs per state, per round
};

double thread_cpu_us() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// 2 threads against 1 per batch call of n points: per-call threads and the pool, each family
// (biaxial s, biaxial s and J, general s and J). Each run visits K steps of a sequence of n
// points (about 2^15 states a run), one batch per step, warm workspaces; wall time of every
// call, the variants interleaved per round. Two estimates from the same calls: the median
// round (what this machine's load gave), and the sum over the calls of each call's fastest
// round (the call index k is the same states in every round: its fastest round is the one
// least disturbed by other processes; on a loaded machine the closer to free cores).
void threads_table(int rounds) {
  using gt::detail::BatchThreads;
  const int ns[] = {64, 128, 256, 1024, 4096};
  gt::ModelParams biax;
  gt::ModelParams gen;
  gen.chi = 0.3, gen.k_s = 300, gen.k_ns = 900;
  struct Family {
    const char* name;
    const gt::ModelParams* prm;
    bool general, tangent;
  };
  const Family fams[] = {{"biaxial, s", &biax, false, false},
                         {"biaxial, s and J", &biax, false, true},
                         {"general, s and J", &gen, true, true}};
  // [n][family][estimate]: µs per state of 1 thread, speed-ups of per-call threads and the pool
  struct Cell {
    double us1, call, pool;
  };
  std::vector<std::array<std::array<Cell, 2>, 3>> cells;
  for (int n : ns) {
    const int K = std::max(8, (1 << 15) / n);
    cells.emplace_back();
    for (size_t fi = 0; fi < std::size(fams); ++fi) {
      const Family& f = fams[fi];
      const Sequence seq = make("", *f.prm, f.general, n, K, 3);
      std::vector<gt::Workspace> ws(n);
      std::vector<double> s(static_cast<size_t>(n) * K * 6), J(f.tangent ? static_cast<size_t>(n) * K * 36 : 0);
      // the wall time of each call of one run, µs
      auto run = [&](int threads, BatchThreads how) {
        std::vector<double> us(K);
        std::fill(ws.begin(), ws.end(), gt::Workspace{});
        for (int k = 0; k < K; ++k) {
          const size_t i = static_cast<size_t>(k) * n;
          gt::Batch b;
          b.n = n, b.q = &seq.q[i * 6], b.s = &s[i * 6], b.J = f.tangent ? &J[i * 36] : nullptr;
          b.ws = ws.data(), b.threads = threads;
          const auto t0 = Clock::now();
          gt::detail::evaluate_batch(seq.model, b, gt::Kernels::automatic, how, 1);
          us[k] = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        }
        return us;
      };
      std::vector<std::vector<double>> t[3];  // 1 thread, per-call threads, pool: [round][call]
      run(2, BatchThreads::pool);             // warm-up (starts the pool)
      for (int r = 0; r < rounds; ++r) {
        t[0].push_back(run(1, BatchThreads::pool));
        t[1].push_back(run(2, BatchThreads::per_call));
        t[2].push_back(run(2, BatchThreads::pool));
      }
      double med[3], best[3];
      for (int v = 0; v < 3; ++v) {
        std::vector<double> totals;
        for (const auto& round : t[v]) totals.push_back(std::accumulate(round.begin(), round.end(), 0.0));
        med[v] = median(totals);
        best[v] = 0;
        for (int k = 0; k < K; ++k) {
          double b = t[v][0][k];
          for (const auto& round : t[v]) b = std::min(b, round[k]);
          best[v] += b;
        }
      }
      const double states = double(n) * K;
      cells.back()[fi][0] = {med[0] / states, med[0] / med[1], med[0] / med[2]};
      cells.back()[fi][1] = {best[0] / states, best[0] / best[1], best[0] / best[2]};
    }
  }
  const char* estimate[2] = {"the median round", "each call's fastest round, summed"};
  for (int e = 0; e < 2; ++e) {
    std::printf("\nthreads (%s of %d interleaved rounds): 2 threads against 1 per batch call of n points,\n"
                "wall time 1 thread / wall time 2 threads; call: per-call std::threads, pool: the worker pool\n",
                estimate[e], rounds);
    std::printf("  %6s", "n");
    for (const Family& f : fams) std::printf(" | %-22s", f.name);
    std::printf("\n  %6s", "");
    for (size_t k = 0; k < std::size(fams); ++k) std::printf(" | %8s %6s %6s", "1 thr us", "call", "pool");
    std::printf("\n");
    for (size_t i = 0; i < std::size(ns); ++i) {
      std::printf("  %6d", ns[i]);
      for (size_t fi = 0; fi < std::size(fams); ++fi) {
        const Cell& c = cells[i][fi][e];
        std::printf(" | %8.3f %6.2f %6.2f", c.us1, c.call, c.pool);
      }
      std::printf("\n");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::printf("usage: bench_material [points = 256] [steps = 100] [rounds = 15]\n"
                "       bench_material threads [rounds = 15]\n"
                "  cold against warm evaluate_point and evaluate_batch on path-like sequences (biaxial and\n"
                "  general), s and s and J, the median round in µs per state; pin it (taskset -c 0).\n"
                "  threads: 2 threads against 1 per batch call of 64 to 4096 points, the pool against\n"
                "  per-call threads, wall time (never pin it: it needs two cores).\n");
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "threads") {
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 15;
    if (rounds < 1 || argc > 3) {
      std::fprintf(stderr, "bench_material threads: rounds = %s: must be one integer >= 1\n", argc > 2 ? argv[2] : "");
      return 2;
    }
    threads_table(rounds);
    return 0;
  }
  const int P = argc > 1 ? std::atoi(argv[1]) : 256;
  const int K = argc > 2 ? std::atoi(argv[2]) : 100;
  const int rounds = argc > 3 ? std::atoi(argv[3]) : 15;
  if (P < 1 || K < 1 || rounds < 1) {
    std::fprintf(stderr, "bench_material: points = %d, steps = %d, rounds = %d: each must be an integer >= 1\n", P, K,
                 rounds);
    return 2;
  }
  gt::ModelParams biax;
  gt::ModelParams gen;
  gen.chi = 0.3, gen.k_s = 300, gen.k_ns = 900;
  std::vector<Sequence> seqs;
  seqs.push_back(make("biaxial path (kappa = 0, chi = 0)", biax, false, P, K, 1));
  seqs.push_back(make("general path (shear, curvature, chi = 0.3)", gen, true, P, K, 2));
  std::printf("bench_material: %d material points x %d steps per sequence, %d rounds (median)\n", P, K, rounds);

  for (const Sequence& seq : seqs) {
    const size_t n = static_cast<size_t>(seq.P) * seq.K;
    std::vector<gt::Workspace> ws(seq.P);
    std::vector<double> s(n * 6), J(n * 36);
    long warm = 0, states = 0, cold_fns = 0;
    auto each = [&](bool tangent, bool use_ws) {
      return [&, tangent, use_ws](const Sequence& q) {
        std::fill(ws.begin(), ws.end(), gt::Workspace{});
        for (int k = 0; k < q.K; ++k)
          for (int p = 0; p < q.P; ++p) {
            const size_t i = static_cast<size_t>(k) * q.P + p;
            gt::PointInfo info;
            q.model.evaluate_point(&q.q[i * 6], &s[i * 6], tangent ? &J[i * 36] : nullptr, nullptr,
                                   use_ws ? &info : nullptr, use_ws ? &ws[p] : nullptr);
            if (use_ws) warm += info.warm, cold_fns += info.cold_functions, ++states;
          }
      };
    };
    auto batch = [&](bool tangent, int threads) {
      return [&, tangent, threads](const Sequence& q) {
        std::fill(ws.begin(), ws.end(), gt::Workspace{});
        for (int k = 0; k < q.K; ++k) {  // one batch over the points per step
          const size_t i = static_cast<size_t>(k) * q.P;
          gt::Batch b;
          b.n = q.P, b.q = &q.q[i * 6], b.s = &s[i * 6], b.J = tangent ? &J[i * 36] : nullptr;
          b.ws = ws.data(), b.threads = threads;
          q.model.evaluate_batch(b);
        }
      };
    };
    auto eval = [&](bool tangent) {
      return [&, tangent](const Sequence& q) {
        for (size_t i = 0; i < n; ++i) {
          gt::State x;
          std::copy(&q.q[i * 6], &q.q[i * 6] + 6, x.begin());
          g_sink = g_sink + q.model.evaluate(x, tangent).s[3];
        }
      };
    };
    std::vector<Variant> v = {
        {"evaluate(), cold, s", eval(false), false, {}},
        {"evaluate_point, cold, s", each(false, false), false, {}},
        {"evaluate_point, warm, s", each(false, true), false, {}},
        {"evaluate_batch, warm, 1 thread, s", batch(false, 1), false, {}},
        {"evaluate_batch, warm, 2 threads, s (wall)", batch(false, 2), true, {}},
        {"evaluate(), cold, s and J", eval(true), false, {}},
        {"evaluate_point, cold, s and J", each(true, false), false, {}},
        {"evaluate_point, warm, s and J", each(true, true), false, {}},
        {"evaluate_batch, warm, 1 thread, s and J", batch(true, 1), false, {}},
        {"evaluate_batch, warm, 2 threads, s and J (wall)", batch(true, 2), true, {}},
    };
    for (auto& x : v) x.run(seq);  // warm-up
    warm = states = cold_fns = 0;
    for (int r = 0; r < rounds; ++r)
      for (auto& x : v) {
        const auto t0 = Clock::now();
        const double c0 = thread_cpu_us();
        x.run(seq);
        const double c1 = thread_cpu_us();
        const double wall = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        x.us.push_back((x.wall ? wall : c1 - c0) / n);
      }
    std::printf("\n%s: %zu states; warm: %.1f%% of the calls without any cold root search, %.3f cold "
                "boundary functions per call\n",
                seq.name, n, 100.0 * warm / std::max(1L, states), double(cold_fns) / std::max(1L, states));
    std::printf("  %-44s %9s %10s\n", "variant", "us/state", "vs cold pt");
    for (size_t k = 0; k < v.size(); ++k) {
      const double base = median(v[k < 5 ? 1 : 6].us);
      std::printf("  %-44s %9.3f %10.2f\n", v[k].name.c_str(), median(v[k].us), median(v[k].us) / base);
    }
  }
  return 0;
}
