// Warm start and batch under the laws of LAWS.md (issue 22 item 2: "warm start, batch ... work
// with any law"): rolling_limit and hertz_mindlin on states of tests/support/sampling.hpp, with
// the criteria of test_material.cpp's paper-law tests.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "gt/model.hpp"
#include "tests/support/sampling.hpp"
#include "tests/support/warm_compare.hpp"

namespace {

struct Point {
  gt::Status st = gt::Status::ok;
  double s[6] = {}, J[36] = {};
  std::vector<gt::Region> regions;
  gt::PointInfo info;
};

Point point(const gt::Model& m, const gt::State& q, gt::Workspace* ws = nullptr) {
  Point p;
  gt::Region buf[64];
  gt::RegionBuffer rb{buf, 64, 0};
  p.st = m.evaluate_point(q.data(), p.s, p.J, &rb, &p.info, ws);
  if (p.st == gt::Status::ok) p.regions.assign(buf, buf + rb.count);
  return p;
}

bool same_bits(const double* a, const double* b, int n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// A loading path of one material point: 40 steps from 0.8 q to q (small increments, so that
// the workspace's certificates hold on most steps).
std::vector<gt::State> path_to(const gt::State& q) {
  std::vector<gt::State> v;
  for (int k = 0; k <= 40; ++k) {
    gt::State x;
    for (int i = 0; i < 6; ++i) x[i] = q[i] * (0.8 + 0.2 * k / 40.0);
    v.push_back(x);
  }
  return v;
}

struct Stats {
  int states = 0, warm = 0;
  double s_ulps = 0, J_ulps = 0;
};

// Warm (one workspace along seq) against cold, by tests/support/warm_compare.hpp: the criteria
// of test_material.cpp's paper-law tests (regions, s within the Leibniz term of the boundaries'
// shift plus 64 eps of the scale, J within 64 eps of its block scale widened as s's bound).
void warm_against_cold(const gt::Model& m, const std::vector<gt::State>& seq, Stats& st) {
  gt::Workspace ws{};
  for (const gt::State& q : seq) {
    const Point w = point(m, q, &ws), c = point(m, q);
    REQUIRE(w.st == c.st);
    if (c.st != gt::Status::ok) continue;
    ++st.states;
    st.warm += w.info.warm;
    INFO("law " << m.params().law << " state " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " " << q[4]
                << " " << q[5]);
    const gt::test::WarmColdDiff d = gt::test::check_warm_against_cold(m, q, w.s, w.J, w.regions, c.s, c.J, c.regions);
    st.s_ulps = std::max(st.s_ulps, d.s_ulps);
    st.J_ulps = std::max(st.J_ulps, d.J_ulps);
  }
}

constexpr const char* kLaws[] = {"rolling_limit", "hertz_mindlin"};

}  // namespace

TEST_CASE("every law: the warm start agrees with the cold evaluation along paths to sampled states",
          "[material][warm][rolling][hertz]") {
  for (const char* law : kLaws) {
    std::mt19937_64 rng(2204);
    Stats st;
    for (int n = 0; n < 36; ++n) {  // six of each of the six families
      const gt::test::Sample smp = gt::test::draw(rng, n, law);
      const gt::Model m(smp.p);
      warm_against_cold(m, path_to(smp.q), st);
    }
    INFO("law " << law);
    REQUIRE(st.states > 36 * 20);  // most states lie in (3.23)'s range
    // The certificate must hold on most steps (else the warm start would not be exercised).
    CHECK(st.warm > st.states / 2);
    WARN(law << ": warm " << st.warm << "/" << st.states << ", largest warm-cold differences s " << st.s_ulps
              << " eps, J " << st.J_ulps << " eps of the scale");
  }
}

TEST_CASE("every law: evaluate_batch equals single calls bit for bit, any thread count, cold and warm",
          "[material][batch][rolling][hertz]") {
  for (const char* law : kLaws) {
    INFO("law " << law);
    std::mt19937_64 rng(2205);
    const gt::test::Sample first = gt::test::draw(rng, 5, law);  // k_s != k_ns, fabric: the general kernels
    const gt::Model m(first.p);
    // n above 4 × 64 (a thread per 64 points at most): several chunks run on other threads.
    constexpr int n = 300;
    std::vector<double> q(6 * n), q2(6 * n), s1(6 * n), J1(36 * n), s1w(6 * n), J1w(36 * n);
    std::vector<gt::Status> st1(n);
    for (int i = 0; i < n; ++i) {
      const gt::State x = gt::test::draw(rng, i, law).q;
      std::copy(x.begin(), x.end(), q.begin() + 6 * i);
      for (int k = 0; k < 6; ++k) q2[6 * i + k] = x[k] * (1 + 1e-4);  // the next load step
    }
    // the single calls: cold, then a second step warm from a workspace per point
    std::vector<gt::Workspace> ws1(n);
    int ok = 0;
    for (int i = 0; i < n; ++i) {
      st1[i] = m.evaluate_point(&q[6 * i], &s1[6 * i], &J1[36 * i], nullptr, nullptr, &ws1[i]);
      ok += st1[i] == gt::Status::ok;
      m.evaluate_point(&q2[6 * i], &s1w[6 * i], &J1w[36 * i], nullptr, nullptr, &ws1[i]);
    }
    REQUIRE(ok > n * 3 / 4);
    for (int threads : {1, 2, 0}) {
      INFO("threads " << threads);
      std::vector<gt::Workspace> ws(n);
      std::vector<double> s(6 * n), J(36 * n);
      std::vector<gt::Status> st(n);
      gt::Batch b;
      b.n = n, b.q = q.data(), b.s = s.data(), b.J = J.data(), b.status = st.data(), b.ws = ws.data();
      b.threads = threads;
      m.evaluate_batch(b);
      for (int i = 0; i < n; ++i) {
        CHECK(st[i] == st1[i]);
        if (st1[i] != gt::Status::ok) continue;
        CHECK(same_bits(&s[6 * i], &s1[6 * i], 6));
        CHECK(same_bits(&J[36 * i], &J1[36 * i], 36));
      }
      b.q = q2.data();  // the second step, warm from the batch's workspaces
      m.evaluate_batch(b);
      for (int i = 0; i < n; ++i) {
        if (st1[i] != gt::Status::ok || st[i] != gt::Status::ok) continue;
        CHECK(same_bits(&s[6 * i], &s1w[6 * i], 6));
        CHECK(same_bits(&J[36 * i], &J1w[36 * i], 36));
      }
    }
  }
}
