// The constitutive model at one state: stress, couple stress, consistent tangent, regions.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "gt/params.hpp"
#include "gt/types.hpp"

namespace gt {

// One contact direction: mode by the rule of MODEL.md §6, relative motion (3.14)–(3.16) and
// forces (3.1)–(3.5), all from the generated law set (the law lives in generator/laws.cpp only).
struct Contact {
  Mode mode = Mode::none;
  double du_n = 0, du_t = 0, dw = 0;  // relative displacements and rotation
  double f_n = 0, f_t = 0, M = 0;     // normal, tangential force [N] and moment [N m]
};

struct Evaluation {
  Response s{};
  Tangent J{};
  Tangent J_leibniz{};          // the part of J from moving region boundaries (diagnostic)
  std::vector<Region> regions;  // cover the circle, adjacent regions differ in mode
  double nu = 0.0;              // void ratio at this state, (3.25)
  bool reduced_kernel = false;  // true when the κ = 0, χ = 0 kernel variant was used
};

// The natural scale of the blocks of J: max |∂σ/∂ε| (C). ∂σ/∂κ and ∂μ/∂ε are of order R·C,
// ∂μ/∂κ of order R²·C, since κ and μ carry one length (R) each; used to measure errors.
double block_scale(const Tangent& J, double R);


// ---------------------------------------------------------------- the material-point API
// What a finite-element code calls at every quadrature point (Model::evaluate_point and
// Model::evaluate_batch below): no exception, no allocation, caller-owned memory, a status.

// A caller-owned buffer for the contact-mode regions of one evaluation (optional output).
struct RegionBuffer {
  Region* data = nullptr;
  int capacity = 0;
  int count = 0;  // written: the number of regions (also when it exceeds capacity)
};

// Per-point warm-start memory, owned by the caller (one per material point). Value-initialised
// (Workspace{}) it is empty and the next call takes the cold path. Trivially copyable.
// What it keeps, per boundary function h_c, h_+, h_- (runtime/core/warm_roots.hpp): the
// polynomial and roots of the last cold root search (the anchor), a window around each root
// and a lower bound of |h| outside the windows (the certificate), and the last roots found.
// A call whose boundary function is close enough to the anchor that no root can have been
// born or lost refines the last roots in their windows (Halley, as the cold search does); a
// function of degree 1 in its search variable (every one at κ = 0, χ = 0) has its root count
// certified in closed form instead (and its roots refined from their closed form); otherwise
// that function is searched cold and re-anchored.
// Results equal the cold path's: the same regions, boundaries to rounding (~2 ulp), s and J
// to the rounding that moves with them (a few eps of their scale). One workspace may
// follow any state sequence and any Model: the certificate is checked against the polynomial
// itself, so a stale or foreign workspace only costs a cold search.
// strict (off by default): J to 4 ulp of the cold path's, the reading. Where the couple
// integrand jumps at a boundary (M = k Δω, Δω = 2R κ_a n_a ≠ 0 where κ ≠ 0: to 0 at contact
// loss, and k_ns Δω ↔ k_s Δω at a slip boundary when k_s ≠ k_ns), J's Leibniz term moves by
// O(1) of J's scale per radian of the boundary, so boundaries 1-2 ulp apart give J up to ~6 eps
// apart (verification/PERFORMANCE.md, 2026-12-20 (2)). strict searches those functions cold when
// J is asked; the others are continuous there and J is stationary in their boundaries.
struct Workspace {
  bool valid = false;
  bool strict = false;
  double data[120] = {};  // the model's own bookkeeping (previous roots and their certificate)
};

// Optional facts about one evaluation.
struct PointInfo {
  double nu = 0.0;              // void ratio (3.25)
  bool reduced_kernel = false;  // the κ = 0, χ = 0 kernels were used
  bool warm = false;            // the workspace's roots were refined (no cold root search)
  int cold_functions = 0;       // of h_c, h_+, h_-, how many had their roots searched cold (0-3)
};

enum class Kernels { automatic, general };  // general: never the κ = 0, χ = 0 kernels

// n states at q + i*q_stride (doubles), responses at s + i*s_stride, tangents at
// J + i*J_stride (J null: none), a status per point (status and/or status_code; null: none),
// workspaces ws[i] (null: all cold). Strides are in doubles and must be at least 6 (s, q) and 36 (J).
struct Batch {
  std::size_t n = 0;
  const double* q = nullptr;
  std::ptrdiff_t q_stride = 6;
  double* s = nullptr;
  std::ptrdiff_t s_stride = 6;
  double* J = nullptr;
  std::ptrdiff_t J_stride = 36;
  Status* status = nullptr;
  int* status_code = nullptr;  // the same statuses as int (C and Python callers); null: none
  Workspace* ws = nullptr;
  // 1: the calling thread; 0: std::thread::hardware_concurrency(); else at most that many, and
  // no more than one per 64 points (handing a chunk to another thread costs a few points).
  int threads = 1;
};

class Model {
 public:
  explicit Model(ModelParams p);  // validates p; kernels of the law named by p.law
  // Validates p; the given kernels (p.law is not looked up). A LawHandle comes only from the
  // runtime (the registry of generated laws, or kernels its tests generate afresh).
  Model(ModelParams p, const LawHandle& law);
  const ModelParams& params() const { return p_; }
  const ContactParams& contact_params() const { return cp_; }  // params().contact(), computed once
  const LawHandle& law() const { return *law_; }
  // This model (the same kernels) with another void_ratio_limit: the analysis option's.
  Model with_void_ratio_limit(VoidRatioLimit l) const {
    Model m = *this;
    m.p_.void_ratio_limit = l;
    return m;
  }
  // Throws std::domain_error when the state's void ratio (3.25) leaves the range of (3.23),
  // std::invalid_argument for a non-finite q or a result that overflows double (naming the
  // value, the state and the parameters), std::runtime_error for Status::iteration_limit.
  // allow_reduced = false forces the general kernels even where κ = 0 and χ = 0.
  // A wrapper over evaluate_point's path (the same numbers), plus the messages.
  Evaluation evaluate(const State& q, bool with_tangent = true, bool allow_reduced = true) const;
  // The material-point call: q[6] in; s[6] out; J[36] row-major ∂s_i/∂q_j or null (not
  // computed); regions, info, ws optional. Throws nothing and allocates nothing. Anything but
  // Status::ok leaves s and J unspecified (region_capacity: s, J computed, regions->count set,
  // nothing copied). Without ws, results equal evaluate() bit for bit (the same code path;
  // evaluate() wraps it); with ws, they equal it to rounding (see Workspace). regions: the
  // regions over [0, 2π) as Evaluation::regions lists them; a negative capacity is
  // invalid_argument. Status order of the checks: q finite, ν in range, boundary functions
  // finite, roots, s then J finite, region capacity.
  Status evaluate_point(const double* q, double* s, double* J = nullptr, RegionBuffer* regions = nullptr,
                        PointInfo* info = nullptr, Workspace* ws = nullptr,
                        Kernels kernels = Kernels::automatic) const noexcept;
  // n evaluate_point calls (bitwise identical to them, whatever the thread count). Returns ok
  // when every point is ok, else the status of the first point (in index order) that is not;
  // invalid_argument (nothing evaluated) for null q or s with n > 0, or a stride too small.
  // With threads > 1 the points go in that many contiguous chunks (the partition depends only on
  // n and the thread count), run by the calling thread (the first chunk, then any left) and by a
  // process-wide pool of threads, started on first use, kept until exit, shared by all callers:
  // one fewer than the CPUs of the process's affinity mask (none under taskset -c 0). Only
  // starting pool threads allocates; if the system refuses them, the calling thread runs the
  // chunks (never std::terminate). Safe from several threads at once, and in a forked child.
  Status evaluate_batch(const Batch& b, Kernels kernels = Kernels::automatic) const noexcept;
  // The contact of direction θ (rad) at state q. Same checks on q as evaluate() (finite,
  // void ratio in range, finite boundary functions).
  Contact contact(const State& q, double theta) const;
  // The contact-mode regions over the whole circle [0, 2π) (general path, no kernels):
  // what a quadrature over the regions needs. Same checks on q as evaluate().
  std::vector<Region> regions(const State& q) const;
  // The void ratio ν (3.25) at q after evaluate()'s checks of q (finite, ν in the range of
  // (3.23) under params().void_ratio_limit); throws as documented at evaluate().
  double checked_void_ratio(const State& q) const;

 private:
  ModelParams p_;
  ContactParams cp_;
  const LawHandle* law_;
};

}  // namespace gt
