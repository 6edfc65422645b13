// The C++ API side of test_capi.c: what gt/model.hpp gives for the same parameters and states,
// through extern "C" functions (the test itself is C). Parameters come in as (name, text) pairs
// and go through gt::ModelParams::set and gt::Model as the CLI's --set does.
#include <exception>
#include <random>
#include <string>

#include "../support/sampling.hpp"
#include "gt/model.hpp"

namespace {

thread_local std::string last_error;

gt::Model make(const char* const* names, const char* const* values, int n) {
  gt::ModelParams p;
  for (int i = 0; i < n; ++i) p.set(names[i], values[i]);
  return gt::Model(p);
}

}  // namespace

extern "C" {

// The message of the exception the C++ API throws for these parameters; "" when none.
const char* ref_create_error(const char* const* names, const char* const* values, int n) {
  try {
    make(names, values, n);
    last_error.clear();
  } catch (const std::exception& e) {
    last_error = e.what();
  }
  return last_error.c_str();
}

// Model::evaluate_point at k consecutive states q[6 i], with one gt::Workspace when warm != 0.
int ref_evaluate(const char* const* names, const char* const* values, int n, const double* q, int k, double* s,
                 double* J, int warm) {
  const gt::Model m = make(names, values, n);
  gt::Workspace ws{};
  int first = 0;
  for (int i = 0; i < k; ++i) {
    const gt::Status st = m.evaluate_point(q + 6 * i, s + 6 * i, J ? J + 36 * i : nullptr, nullptr, nullptr,
                                           warm ? &ws : nullptr);
    if (st != gt::Status::ok && first == 0) first = static_cast<int>(st);
  }
  return first;
}

// Model::evaluate_point's regions at q (from, to, mode in arrays of capacity 64), and the
// number of regions of Model::evaluate(q).regions (the vector API) in *count_evaluate.
int ref_regions(const char* const* names, const char* const* values, int n, const double* q, double* from, double* to,
                int* mode, int* count, int* count_evaluate) {
  const gt::Model m = make(names, values, n);
  gt::Region buf[64];
  gt::RegionBuffer rb{buf, 64, 0};
  double s[6];
  const gt::Status st = m.evaluate_point(q, s, nullptr, &rb);
  *count = rb.count;
  for (int i = 0; i < rb.count && i < 64; ++i) {
    from[i] = buf[i].from;
    to[i] = buf[i].to;
    mode[i] = static_cast<int>(buf[i].mode);
  }
  const gt::State x{q[0], q[1], q[2], q[3], q[4], q[5]};
  const auto regions = m.evaluate(x, false).regions;
  *count_evaluate = static_cast<int>(regions.size());
  for (int i = 0; i < *count_evaluate && i < rb.count && i < 64; ++i)
    if (static_cast<int>(regions[i].mode) != mode[i]) *count_evaluate = -1;  // a mode differs
  return static_cast<int>(st);
}

double ref_param(const char* const* names, const char* const* values, int n, const char* name) {
  return make(names, values, n).params().get(name);
}

// k states of tests/support/sampling.hpp's families (draw with law `law`, seed `seed`) into q[6 k].
void ref_law_states(const char* law, unsigned seed, int k, double* q) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < k; ++i) {
    const gt::State x = gt::test::draw(rng, i, law).q;
    for (int j = 0; j < 6; ++j) q[6 * i + j] = x[j];
  }
}

const char* ref_status_message(int s) { return gt::status_message(static_cast<gt::Status>(s)); }
const char* ref_status_name(int s) { return gt::status_name(static_cast<gt::Status>(s)); }

}  // extern "C"
