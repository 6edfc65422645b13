// bench_fe: time per Newton iteration of shearband-fe, split into assembly (without the material
// evaluation), the material evaluation (CosseratMaterial::evaluate with tangent at every Gauss
// point) and the linear solve; one VTU write (write_vtu: the cell fields, DataOut, the files)
// timed separately; the peak resident memory per rank; at several mesh sizes, on 1 rank and on
// all ranks of the run, measured side by side in one run: rank 0 alone first (the other ranks
// wait in a barrier), then all. The specimen is the default scene without imperfection
// (homogeneous: the same Newton work at every mesh size), a few load steps. A benchmark, not a
// test: it checks nothing.
#include <deal.II/base/mpi.h>
#include <mpi.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/fe/process_memory.hpp"
#include "runtime/fe/biaxial_fe.hpp"

namespace {

constexpr const char* kHelp =
    "bench_fe [h ...] [--steps N] [--solver S[,S...]] [--no-solo] [--wait poll|sleep]\n"
    "  Time per Newton iteration of the default specimen (10 x 20 diameters, imperfection none, Q2/Q2:\n"
    "  3(2nx+1)(2ny+1) unknowns, nx = round(10/h), ny = round(20/h)) at element sizes h [diameters]\n"
    "  (default 1 0.5 0.25), N load steps (default 3) of Delta = 0.05 h each (Delta/H = 0.0025 h, see\n"
    "  below), on rank 0 alone and then on all ranks of mpirun (--no-solo: all ranks only); during\n"
    "  the solo run the other ranks wait in MPI_Barrier (--wait poll, the default) or sleep\n"
    "  (--wait sleep; see sleeping_barrier in the source for which is fair where).\n"
    "  S: mumps (default), gmres_amg, gamg ([loading] solver); several, comma-separated (mumps,gamg):\n"
    "  each h is run with each in turn, side by side (rows in that order, the solver in the last column).\n"
    "  Columns, per Newton iteration (= per linear solve; the assembly includes each step's final\n"
    "  residual check), the slowest rank:\n"
    "    assembly_ms (without the material), material_ms, solve_ms, iter_ms (their sum);\n"
    "    lin_its: GMRES iterations per linear solve (0: MUMPS); out_ms: one write_vtu at the last step\n"
    "    (cell fields, DataOut, files; MiB written in vtu_MiB); setup_s: mesh, dofs, sparsity;\n"
    "    run_s: the whole run_biaxial; rss_MiB: peak resident memory (VmHWM, reset before each run)\n"
    "    summed over ranks; above_MiB: that peak less each rank's RSS before the run; B/unknown:\n"
    "    above_MiB per unknown; cpu: the least over ranks of CPU time / wall time of the run (< 1:\n"
    "    a rank did not have its core all the time; waiting ranks poll, so near 1 need not mean\n"
    "    work); load: /proc/loadavg (1 min) before -> after the run.\n"
    "  Then the speedup per phase from 1 rank to all ranks (wall time), and the CPU times of the\n"
    "  runs (largest rank): on a machine shared by other sessions (autogroup scheduling gives each\n"
    "  session an equal share, whatever its nice), the CPU-time ratio is the speedup that dedicated\n"
    "  cores would show, less memory-bandwidth effects; waiting ranks poll, so waits count as CPU.\n"
    "  The step: Delta = 0.05 h keeps the rows comparable with the runs before CosseratFE's first-step\n"
    "  tangent predictor (before it the first iterate put Delta into the top row of cells and the\n"
    "  void ratio left (3.23) there above Delta/h ~ 0.05; shearband-fe stopped at h <= 0.125).\n"
    "  Threads: MUMPS/OpenBLAS/OpenMP use what OMP_NUM_THREADS and OPENBLAS_NUM_THREADS allow\n"
    "  (printed); set both to 1 for a 1-core rank.\n"
    "  Example: OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 OMPI_MCA_mpi_yield_when_idle=1 \\\n"
    "           mpirun -np 2 bench_fe 0.5 0.125 --steps 2\n";

using Clock = std::chrono::steady_clock;

// Δ per load step over h (see kHelp): before the first-step tangent predictor Δ/h = 0.1 failed at
// the first iterate (h = 1, 0.5, 0.25 alike) and 0.05 converged; kept for comparable rows.
constexpr double kDeltaOverH = 0.05;

struct Row {
  unsigned long dofs = 0;
  int ranks = 0, newton = 0, cuts = 0, linear = 0;
  std::string status;
  double assembly = 0, material = 0, solve = 0;  // per Newton iteration [ms], slowest rank
  double output = 0, vtu_mib = 0;                // one write_vtu [ms], slowest rank; its files [MiB]
  double setup = 0, total = 0;                   // [s]
  double rss = 0, rss_above = 0, rss_max = 0;    // [MiB]: peak summed over ranks, less the start; largest rank's
  double load0 = 0, load1 = 0;
  double cpu_share = 0;                          // least over ranks of (user + system CPU) / wall
  double cpu = 0;                                // the largest rank's CPU time of the run [s]
  double iteration() const { return assembly + material + solve; }
};

double loadavg() {
  std::ifstream f("/proc/loadavg");
  double l = -1;
  f >> l;
  return l;
}

// This process's user + system CPU time [s].
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double dir_mib(const std::string& dir) {
  double b = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) b += static_cast<double>(e.file_size());
  return b / (1024.0 * 1024.0);
}

// One run on comm; vtu_dir is empty afterwards.
Row measure(const gt::fe::FeScene& sc, MPI_Comm comm, const std::string& vtu_dir) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  Row r;
  r.load0 = loadavg();
  MPI_Barrier(comm);
  gt::bench::reset_peak();
  const double rss0 = gt::bench::status_mib("VmRSS");
  const double cpu0 = cpu_seconds();
  const auto wall0 = Clock::now();
  double t_out = 0;
  // The last step's state, written once as shearband-fe writes it (a collective call).
  const double last = sc.loading.strain_max * (1 - 1e-12);
  auto on_step = [&](const gt::fe::StepRecord& s, const gt::fe::CosseratFE& fe) {
    if (s.strain < last) return;
    MPI_Barrier(comm);
    const auto t0 = Clock::now();
    fe.write_vtu(vtu_dir, "bench", static_cast<unsigned>(s.step));
    t_out = std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto run = gt::fe::run_biaxial(sc, "", comm, false, on_step);
  const double peak = gt::bench::status_mib("VmHWM");
  const double cpu = cpu_seconds() - cpu0;
  const double share = cpu / std::chrono::duration<double>(Clock::now() - wall0).count();
  MPI_Allreduce(&share, &r.cpu_share, 1, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(&cpu, &r.cpu, 1, MPI_DOUBLE, MPI_MAX, comm);
  // The slowest rank's phase times: the phases end in collective operations.
  double t[5] = {run.t_assembly - run.t_material, run.t_material, run.t_solve, t_out, run.t_total}, tm[5];
  MPI_Allreduce(t, tm, 5, MPI_DOUBLE, MPI_MAX, comm);
  double m[2] = {peak, peak - rss0}, ms[2], mx = 0;
  MPI_Allreduce(m, ms, 2, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(&peak, &mx, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Barrier(comm);
  if (rank == 0) {
    r.vtu_mib = dir_mib(vtu_dir);
    for (const auto& e : std::filesystem::directory_iterator(vtu_dir)) std::filesystem::remove(e.path());
  }
  r.dofs = run.dofs;
  r.ranks = run.ranks;
  r.newton = run.newton_total;
  r.cuts = run.cuts_total;
  r.linear = run.linear_total;
  r.status = run.status;
  const double n = run.newton_total > 0 ? run.newton_total : 1;
  r.assembly = 1e3 * tm[0] / n;
  r.material = 1e3 * tm[1] / n;
  r.solve = 1e3 * tm[2] / n;
  r.output = 1e3 * tm[3];
  r.total = tm[4];
  r.setup = run.t_setup;
  r.rss = ms[0];
  r.rss_above = ms[1];
  r.rss_max = mx;
  r.load1 = loadavg();
  return r;
}

// A barrier whose waiting ranks sleep (MPI_Barrier polls, even with yield_when_idle). Which wait
// is fair depends on the machine: on dedicated cores either; under autogroup scheduling a session's
// share is split among its runnable processes, so a polling rank 1 keeps the per-process share of
// the solo run equal to that of the 2-rank run (--wait poll, the default), a sleeping one gives
// the solo rank the whole share (--wait sleep).
void sleeping_barrier(MPI_Comm comm) {
  MPI_Request req;
  MPI_Ibarrier(comm, &req);
  for (int done = 0;;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
    usleep(10000);
  }
}

const char* env_or(const char* k, const char* dflt) {
  const char* v = std::getenv(k);
  return v ? v : dflt;
}

}  // namespace

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);  // MPI and PETSc
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<double> hs;
  int steps = 3;
  bool solo_too = true, sleep_wait = false;
  std::vector<std::string> solvers = {"mumps"};
  for (int i = 1; i < argc; ++i) {
    char* end = nullptr;
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) {
      steps = static_cast<int>(std::strtol(argv[++i], &end, 10));
      if (*end || steps < 1 || steps > 1000) {
        if (rank == 0) std::fprintf(stderr, "bench_fe: --steps %s: an integer in [1, 1000]\n", argv[i]);
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--solver") && i + 1 < argc) {
      solvers.clear();
      std::stringstream list(argv[++i]);
      for (std::string s; std::getline(list, s, ',');) {
        if (s != "mumps" && s != "gmres_amg" && s != "gamg") {
          if (rank == 0) std::fprintf(stderr, "bench_fe: --solver %s: mumps, gmres_amg or gamg (comma-separated)\n", s.c_str());
          return 2;
        }
        solvers.push_back(s);
      }
      if (solvers.empty()) {
        if (rank == 0) std::fprintf(stderr, "bench_fe: --solver: at least one of mumps, gmres_amg, gamg\n");
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--wait") && i + 1 < argc) {
      const std::string w = argv[++i];
      if (w != "poll" && w != "sleep") {
        if (rank == 0) std::fprintf(stderr, "bench_fe: --wait %s: poll or sleep\n", w.c_str());
        return 2;
      }
      sleep_wait = w == "sleep";
    } else if (!std::strcmp(argv[i], "--no-solo")) {
      solo_too = false;
    } else if (!std::strcmp(argv[i], "--help")) {
      if (rank == 0) std::fputs(kHelp, stdout);
      return 0;
    } else {
      const double h = std::strtod(argv[i], &end);
      if (*end || !(h >= 0.02 && h <= 10)) {
        if (rank == 0)
          std::fprintf(stderr, "bench_fe: %s: an element size h in [0.02, 10] diameters (or an option, see --help)\n", argv[i]);
        return 2;
      }
      hs.push_back(h);
    }
  }
  if (hs.empty()) hs = {1.0, 0.5, 0.25};
  // The VTU files go to a fresh directory of rank 0's, removed at the end (one machine, or a
  // shared file system on a cluster).
  std::string vtu_dir;
  {
    char buf[4096] = {0};
    if (rank == 0) {
      const std::string tmpl = (std::filesystem::temp_directory_path() / "bench_fe.XXXXXX").string();
      std::snprintf(buf, sizeof buf, "%s", tmpl.c_str());
      if (!mkdtemp(buf)) buf[0] = 0;
    }
    MPI_Bcast(buf, sizeof buf, MPI_CHAR, 0, MPI_COMM_WORLD);
    vtu_dir = buf;
    if (vtu_dir.empty()) {
      if (rank == 0) std::fprintf(stderr, "bench_fe: cannot create a directory for the VTU files in %s\n",
                                  std::filesystem::temp_directory_path().c_str());
      return 1;
    }
  }
  MPI_Comm solo;  // rank 0 alone
  MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &solo);
  if (rank == 0) {
    char host[256] = {0};
    gethostname(host, sizeof host - 1);
    std::string names;
    for (const auto& s : solvers) names += (names.empty() ? "" : ",") + s;
    std::printf("bench_fe: default scene, imperfection none, %d steps of Delta = %.3g h, solver %s, %d rank(s) on %s; "
                "OMP_NUM_THREADS=%s OPENBLAS_NUM_THREADS=%s OMPI_MCA_mpi_yield_when_idle=%s; solo wait %s; peak memory reset: %s\n",
                steps, kDeltaOverH, names.c_str(), size, host, env_or("OMP_NUM_THREADS", "unset"),
                env_or("OPENBLAS_NUM_THREADS", "unset"), env_or("OMPI_MCA_mpi_yield_when_idle", "unset"), sleep_wait ? "sleep" : "poll",
                gt::bench::reset_peak() ? "yes" : "NO (peaks cover the whole process)");
    std::printf("%6s %8s %5s %6s %4s %7s %11s %11s %10s %10s %8s %8s %7s %7s %8s %9s %9s %9s %5s %11s %s\n", "h",
                "unknowns", "ranks", "newton", "cuts", "lin_its", "assembly_ms", "material_ms", "solve_ms", "iter_ms",
                "out_ms", "vtu_MiB", "setup_s", "run_s", "rss_MiB", "above_MiB", "rank_max", "B/unknown", "cpu", "load",
                "status solver");
  }
  std::vector<std::pair<double, std::string>> runs;  // each h with each solver, side by side
  for (double h : hs)
    for (const auto& s : solvers) runs.emplace_back(h, s);
  for (const auto& [h, solver] : runs) {
    gt::fe::FeScene sc = gt::fe::fe_default_scene();
    sc.specimen.h = h;
    sc.specimen.imperfection = "none";
    sc.loading.strain_step = kDeltaOverH * h / sc.specimen.H;
    sc.loading.strain_max = sc.loading.strain_step * steps;
    sc.loading.solver = solver;
    std::vector<Row> rows;
    if (size > 1 && solo_too) {
      if (rank == 0) rows.push_back(measure(sc, solo, vtu_dir));
      if (sleep_wait) sleeping_barrier(MPI_COMM_WORLD);
      else MPI_Barrier(MPI_COMM_WORLD);
    }
    rows.push_back(measure(sc, MPI_COMM_WORLD, vtu_dir));
    if (rank == 0) {
      for (const Row& r : rows)
        std::printf("%6.3g %8lu %5d %6d %4d %7.1f %11.1f %11.1f %10.1f %10.1f %8.1f %8.1f %7.2f %7.1f %8.0f %9.0f %9.0f "
                    "%9.0f %5.2f %5.2f->%5.2f %s %s\n",
                    h, r.dofs, r.ranks, r.newton, r.cuts, r.newton > 0 ? static_cast<double>(r.linear) / r.newton : 0.0,
                    r.assembly, r.material, r.solve, r.iteration(), r.output, r.vtu_mib, r.setup, r.total, r.rss,
                    r.rss_above, r.rss_max, r.rss_above * 1024.0 * 1024.0 / static_cast<double>(r.dofs), r.cpu_share, r.load0,
                    r.load1, r.status.c_str(), solver.c_str());
      if (rows.size() == 2) {
        const Row &a = rows[0], &b = rows[1];
        std::printf("%6.3g speedup 1 -> %d ranks: assembly %.2fx, material %.2fx, solve %.2fx, iteration %.2fx, "
                    "output %.2fx, run %.2fx; CPU time of the run (largest rank) %.1f s -> %.1f s: %.2fx\n",
                    h, b.ranks, a.assembly / b.assembly, a.material / b.material, a.solve / b.solve,
                    a.iteration() / b.iteration(), a.output / b.output, a.total / b.total, a.cpu, b.cpu,
                    a.cpu / b.cpu);
      }
      std::fflush(stdout);
    }
  }
  if (solo != MPI_COMM_NULL) MPI_Comm_free(&solo);
  if (rank == 0) std::filesystem::remove_all(vtu_dir);
  return 0;
}
