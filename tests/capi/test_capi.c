/* The C ABI of gt/material.h, from C: values equal to the C++ API (reference.cpp), every error
   path, the status codes and messages. Values are compared bitwise: the C ABI only forwards to
   gt::Model::evaluate_point / evaluate_batch, so any difference is a bug of the wrapper.
   Exit status: the number of failed checks (0: all passed). */
#define _POSIX_C_SOURCE 200809L /* popen: the CLI's message for the same bad parameters */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gt/material.h"

/* reference.cpp: the C++ API on the same (name, text) parameters. */
const char* ref_create_error(const char* const* names, const char* const* values, int n);
int ref_evaluate(const char* const* names, const char* const* values, int n, const double* q, int k, double* s,
                 double* J, int warm);
int ref_regions(const char* const* names, const char* const* values, int n, const double* q, double* from, double* to,
                int* mode, int* count, int* count_evaluate);
double ref_param(const char* const* names, const char* const* values, int n, const char* name);
void ref_law_states(const char* law, unsigned seed, int k, double* q);
const char* ref_status_message(int s);
const char* ref_status_name(int s);

static int failures = 0;
#define CHECK(cond)                                                  \
  do {                                                               \
    if (!(cond)) {                                                   \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                    \
    }                                                                \
  } while (0)
#define CHECK_STR(a, b)                                                                              \
  do {                                                                                               \
    const char* a_ = (a);                                                                            \
    const char* b_ = (b);                                                                            \
    if (!a_ || !b_ || strcmp(a_, b_) != 0) {                                                         \
      fprintf(stderr, "%s:%d: CHECK_STR failed:\n  '%s'\n  '%s'\n", __FILE__, __LINE__, a_ ? a_ : "(null)", \
              b_ ? b_ : "(null)");                                                                   \
      ++failures;                                                                                    \
    }                                                                                                \
  } while (0)

static int same(const double* a, const double* b, size_t n) { return memcmp(a, b, n * sizeof(double)) == 0; }

/* Three states in the valid range (void ratio 0.25 + 1.25 (e11 + e22) well inside
   [0.103, 0.442]): κ = 0 (the reduced kernels), a small and a large curvature. */
static const double Q[3][6] = {{-1e-3, 2e-4, -1e-4, -5e-4, 0.0, 0.0},
                               {-1e-3, 2e-4, -1e-4, -5e-4, 0.1, -0.05},
                               {-2e-3, 1e-3, 5e-4, 1e-3, 0.3, 0.2}};

static void test_values(void) {
  char err[512] = "sentinel";
  gt_model* m = gt_model_create(NULL, NULL, 0, err, sizeof err);
  CHECK(m != NULL);
  CHECK_STR(err, ""); /* cleared on success */
  for (int i = 0; i < 3; ++i) {
    double s[6], J[36], s_ref[6], J_ref[36], s_noJ[6], s_noJ_ref[6];
    CHECK(gt_model_evaluate(m, Q[i], s, J) == GT_STATUS_OK);
    CHECK(ref_evaluate(NULL, NULL, 0, Q[i], 1, s_ref, J_ref, 0) == 0);
    CHECK(same(s, s_ref, 6) && same(J, J_ref, 36));
    CHECK(gt_model_evaluate(m, Q[i], s_noJ, NULL) == GT_STATUS_OK);
    CHECK(ref_evaluate(NULL, NULL, 0, Q[i], 1, s_noJ_ref, NULL, 0) == 0);
    CHECK(same(s_noJ, s_noJ_ref, 6));
    CHECK(s[0] < 0.0); /* compression at compressive strain: a value, not an untouched buffer */
  }
  gt_model_destroy(m);

  /* A numeric parameter equals the same text through the C++ API (0.4 is written back exactly). */
  const char* names[] = {"mu", "chi"};
  const double values[] = {0.4, 0.2};
  const char* texts[] = {"0.4", "0.2"};
  m = gt_model_create(names, values, 2, err, sizeof err);
  CHECK(m != NULL);
  double v = 0;
  CHECK(gt_model_get_param(m, "mu", &v) == GT_STATUS_OK && v == 0.4);
  CHECK(gt_model_get_param(m, "chi", &v) == GT_STATUS_OK && v == 0.2);
  CHECK(gt_model_get_param(m, "k_n", &v) == GT_STATUS_OK && v == 4e7); /* the default */
  CHECK_STR(gt_model_law(m), "paper");
  for (int i = 0; i < 3; ++i) {
    double s[6], J[36], s_ref[6], J_ref[36];
    CHECK(gt_model_evaluate(m, Q[i], s, J) == GT_STATUS_OK);
    CHECK(ref_evaluate(names, texts, 2, Q[i], 1, s_ref, J_ref, 0) == 0);
    CHECK(same(s, s_ref, 6) && same(J, J_ref, 36));
  }
  gt_model_destroy(m);
}

static void test_text_parameters(void) {
  char err[512];
  /* f_initial = "g_kn_R" before R: -g k_n R with the final R, whatever the order (as scenes). */
  const char* names[] = {"law", "f_initial", "f_c", "R"};
  const char* values[] = {"cohesive", "g_kn_R", "5", "0.004"};
  gt_model* m = gt_model_create_text(names, values, 4, err, sizeof err);
  CHECK(m != NULL);
  CHECK_STR(gt_model_law(m), "cohesive");
  const double f0 = -0.05 * 4e7 * 0.004; /* -g k_n R, same operation order as FInitialSpec */
  double v = 0;
  CHECK(gt_model_get_param(m, "f_initial", &v) == GT_STATUS_OK && v == f0);
  char f0_text[64];
  snprintf(f0_text, sizeof f0_text, "%.17g", f0);
  const char* ref_values[] = {"cohesive", f0_text, "5", "0.004"};
  for (int i = 0; i < 3; ++i) {
    double s[6], J[36], s_ref[6], J_ref[36];
    CHECK(gt_model_evaluate(m, Q[i], s, J) == GT_STATUS_OK);
    CHECK(ref_evaluate(names, ref_values, 4, Q[i], 1, s_ref, J_ref, 0) == 0);
    CHECK(same(s, s_ref, 6) && same(J, J_ref, 36));
  }
  gt_model_destroy(m);

  /* "printed" is the default (3.2), also after an explicit value; a number is taken as is. */
  const char* n2[] = {"f_initial", "f_initial"};
  const char* v2[] = {"-3", "printed"};
  m = gt_model_create_text(n2, v2, 2, err, sizeof err);
  CHECK(m != NULL);
  CHECK(gt_model_get_param(m, "f_initial", &v) == GT_STATUS_OK && v == ref_param(NULL, NULL, 0, "f_initial"));
  gt_model_destroy(m);
  m = gt_model_create_text(n2, v2, 1, err, sizeof err);
  CHECK(m != NULL);
  CHECK(gt_model_get_param(m, "f_initial", &v) == GT_STATUS_OK && v == -3.0);
  gt_model_destroy(m);
}

static void test_batch(void) {
  gt_model* m = gt_model_create(NULL, NULL, 0, NULL, 0);
  double q[4 * 6], s[4 * 6], J[4 * 36];
  int st[4] = {-1, -1, -1, -1};
  for (int i = 0; i < 4; ++i) memcpy(q + 6 * i, Q[i % 3], sizeof Q[0]);
  for (int threads = 0; threads <= 3; ++threads) {
    memset(s, 0, sizeof s);
    CHECK(gt_model_evaluate_batch(m, 4, q, s, J, st, threads) == GT_STATUS_OK);
    for (int i = 0; i < 4; ++i) {
      double s1[6], J1[36];
      CHECK(gt_model_evaluate(m, q + 6 * i, s1, J1) == GT_STATUS_OK);
      CHECK(st[i] == GT_STATUS_OK);
      CHECK(same(s + 6 * i, s1, 6) && same(J + 36 * i, J1, 36));
    }
  }
  /* Bad points: a status each, the first (in index order) returned, the others evaluated. */
  q[6 + 2] = NAN;
  q[12 + 0] = q[12 + 3] = 0.2; /* void ratio 0.25 + 1.25 * 0.4 = 0.75 > 0.442 */
  CHECK(gt_model_evaluate_batch(m, 4, q, s, NULL, st, 2) == GT_STATUS_NON_FINITE_INPUT);
  CHECK(st[0] == GT_STATUS_OK && st[1] == GT_STATUS_NON_FINITE_INPUT && st[2] == GT_STATUS_VOID_RATIO_OUT_OF_RANGE &&
        st[3] == GT_STATUS_OK);
  double s1[6];
  CHECK(gt_model_evaluate(m, q + 18, s1, NULL) == GT_STATUS_OK && same(s + 18, s1, 6));
  CHECK(gt_model_evaluate_batch(m, 2, q + 12, s, NULL, NULL, 1) == GT_STATUS_VOID_RATIO_OUT_OF_RANGE);
  /* n = 0 needs no arrays; the rest need q and s, and threads >= 0. */
  CHECK(gt_model_evaluate_batch(m, 0, NULL, NULL, NULL, NULL, 1) == GT_STATUS_OK);
  CHECK(gt_model_evaluate_batch(m, 1, NULL, s, NULL, NULL, 1) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_batch(m, 1, q, NULL, NULL, NULL, 1) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_batch(m, 1, q, s, NULL, NULL, -1) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_batch(NULL, 1, q, s, NULL, NULL, 1) == GT_STATUS_INVALID_ARGUMENT);
  gt_model_destroy(m);
}

/* A loading path of 8 steps towards Q[2]: consecutive states of one material point. */
static void path_state(int step, double* q) {
  for (int j = 0; j < 6; ++j) q[j] = Q[2][j] * (step + 1) / 8.0;
}

static void test_workspace(void) {
  gt_model* m = gt_model_create(NULL, NULL, 0, NULL, 0);
  enum { steps = 8 };
  double q[steps * 6], s_ref[steps * 6], J_ref[steps * 36];
  for (int k = 0; k < steps; ++k) path_state(k, q + 6 * k);
  CHECK(ref_evaluate(NULL, NULL, 0, q, steps, s_ref, J_ref, 1) == 0); /* one gt::Workspace */
  gt_workspace* ws = gt_workspace_create(3);
  CHECK(ws != NULL && gt_workspace_size(ws) == 3);
  for (int k = 0; k < steps; ++k) {
    double s[6], J[36];
    CHECK(gt_model_evaluate_ws(m, ws, 1, q + 6 * k, s, J) == GT_STATUS_OK);
    CHECK(same(s, s_ref + 6 * k, 6) && same(J, J_ref + 36 * k, 36));
  }
  /* The batch: point i of ws follows the same path, so each step equals the single-point run. */
  gt_workspace_reset(ws);
  for (int k = 0; k < steps; ++k) {
    double qb[3 * 6], sb[3 * 6], Jb[3 * 36];
    int st[3];
    for (int i = 0; i < 3; ++i) memcpy(qb + 6 * i, q + 6 * k, sizeof Q[0]);
    CHECK(gt_model_evaluate_batch_ws(m, ws, 3, qb, sb, Jb, st, 2) == GT_STATUS_OK);
    for (int i = 0; i < 3; ++i) CHECK(same(sb + 6 * i, s_ref + 6 * k, 6) && same(Jb + 36 * i, J_ref + 36 * k, 36));
  }
  /* After a reset the next call is cold: equal to a call without workspace. */
  gt_workspace_reset(ws);
  double s[6], J[36], s_cold[6], J_cold[36];
  CHECK(gt_model_evaluate_ws(m, ws, 0, Q[1], s, J) == GT_STATUS_OK);
  CHECK(gt_model_evaluate(m, Q[1], s_cold, J_cold) == GT_STATUS_OK);
  CHECK(same(s, s_cold, 6) && same(J, J_cold, 36));
  /* Errors: index or n beyond the workspace, null pointers. */
  CHECK(gt_model_evaluate_ws(m, ws, 3, Q[1], s, J) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_ws(m, NULL, 0, Q[1], s, J) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_ws(NULL, ws, 0, Q[1], s, J) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_ws(m, ws, 0, NULL, s, J) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate_batch_ws(m, ws, 4, q, s_ref, NULL, NULL, 1) == GT_STATUS_INVALID_ARGUMENT);
  gt_workspace_destroy(ws);
  CHECK(gt_workspace_create(0) == NULL);
  CHECK(gt_workspace_size(NULL) == 0);
  gt_workspace_destroy(NULL);
  gt_workspace_reset(NULL);
  gt_model_destroy(m);
}

/* Under every law of LAWS.md: the batch, cold and warm, equals single calls bit for bit for any
   thread count, and the single calls equal the C++ API's (states of tests/support/sampling.hpp). */
static void test_law_batches(void) {
  enum { n = 300 }; /* above 4 x 64: the batch runs chunks on other threads */
  static double q[n * 6], q2[n * 6], s[n * 6], J[n * 36], s1[n * 6], J1[n * 36], s1w[n * 6], J1w[n * 36];
  static double s_ref[n * 6], J_ref[n * 36];
  static int st[n], st1[n];
  const char* laws[2][2] = {{"rolling_limit", "0.1"}, {"hertz_mindlin", "7e10"}};
  for (int l = 0; l < 2; ++l) {
    const char* names[] = {"law", l == 0 ? "eta_r" : "E_p"};
    gt_model* m = gt_model_create_text(names, laws[l], 2, NULL, 0);
    CHECK(m != NULL);
    if (!m) continue;
    ref_law_states(laws[l][0], 2206u + (unsigned)l, n, q);
    for (int i = 0; i < 6 * n; ++i) q2[i] = q[i] * (1 + 1e-4); /* the next load step */
    gt_workspace* ws1 = gt_workspace_create(n);
    int ok = 0;
    for (int i = 0; i < n; ++i) {
      st1[i] = gt_model_evaluate_ws(m, ws1, (size_t)i, q + 6 * i, s1 + 6 * i, J1 + 36 * i);
      ok += st1[i] == GT_STATUS_OK;
      (void)gt_model_evaluate_ws(m, ws1, (size_t)i, q2 + 6 * i, s1w + 6 * i, J1w + 36 * i);
    }
    CHECK(ok > 3 * n / 4);
    /* the C++ API's single cold calls (ref_evaluate without workspace, one state at a time) */
    for (int i = 0; i < n; ++i) {
      if (st1[i] != GT_STATUS_OK) continue;
      CHECK(ref_evaluate(names, laws[l], 2, q + 6 * i, 1, s_ref + 6 * i, J_ref + 36 * i, 0) == 0);
      CHECK(same(s1 + 6 * i, s_ref + 6 * i, 6) && same(J1 + 36 * i, J_ref + 36 * i, 36));
    }
    for (int threads = 0; threads <= 2; ++threads) {
      (void)gt_model_evaluate_batch(m, n, q, s, J, st, threads);
      for (int i = 0; i < n; ++i) {
        CHECK(st[i] == st1[i]);
        if (st1[i] == GT_STATUS_OK) CHECK(same(s + 6 * i, s1 + 6 * i, 6) && same(J + 36 * i, J1 + 36 * i, 36));
      }
      gt_workspace* ws = gt_workspace_create(n);
      (void)gt_model_evaluate_batch_ws(m, ws, n, q, s, J, st, threads);
      for (int i = 0; i < n; ++i)
        if (st1[i] == GT_STATUS_OK) CHECK(same(s + 6 * i, s1 + 6 * i, 6) && same(J + 36 * i, J1 + 36 * i, 36));
      (void)gt_model_evaluate_batch_ws(m, ws, n, q2, s, J, st, threads); /* warm from the first step */
      for (int i = 0; i < n; ++i)
        if (st1[i] == GT_STATUS_OK && st[i] == GT_STATUS_OK)
          CHECK(same(s + 6 * i, s1w + 6 * i, 6) && same(J + 36 * i, J1w + 36 * i, 36));
      gt_workspace_destroy(ws);
    }
    gt_workspace_destroy(ws1);
    gt_model_destroy(m);
  }
}

static void test_regions(void) {
  gt_model* m = gt_model_create(NULL, NULL, 0, NULL, 0);
  double from[64], to[64], from_ref[64], to_ref[64];
  int mode[64], mode_ref[64], count = -1, count_ref = -1, count_evaluate = -1;
  for (int i = 0; i < 3; ++i) {
    CHECK(gt_model_regions(m, Q[i], from, to, mode, 64, &count) == GT_STATUS_OK);
    CHECK(ref_regions(NULL, NULL, 0, Q[i], from_ref, to_ref, mode_ref, &count_ref, &count_evaluate) == 0);
    CHECK(count == count_ref && count == count_evaluate); /* count_evaluate: -1 if a mode differs */
    CHECK(same(from, from_ref, (size_t)count) && same(to, to_ref, (size_t)count));
    CHECK(memcmp(mode, mode_ref, (size_t)count * sizeof(int)) == 0);
  }
  /* Q[2] has several regions (a precondition of the capacity checks below). */
  CHECK(gt_model_regions(m, Q[2], from, to, mode, 64, &count) == GT_STATUS_OK);
  CHECK(count > 1);
  const int all = count;
  count = -1;
  CHECK(gt_model_regions(m, Q[2], from, to, mode, all - 1, &count) == GT_STATUS_REGION_CAPACITY);
  CHECK(count == all);
  count = -1;
  CHECK(gt_model_regions(m, Q[2], NULL, NULL, NULL, 0, &count) == GT_STATUS_REGION_CAPACITY);
  CHECK(count == all);
  CHECK(gt_model_regions(m, Q[2], from, to, mode, 64, NULL) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_regions(m, Q[2], NULL, to, mode, 64, &count) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_regions(m, Q[2], from, to, mode, -1, &count) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_regions(NULL, Q[2], from, to, mode, 64, &count) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_regions(m, NULL, from, to, mode, 64, &count) == GT_STATUS_INVALID_ARGUMENT);
  const double bad[6] = {0.2, 0, 0, 0.2, 0, 0};
  CHECK(gt_model_regions(m, bad, from, to, mode, 64, &count) == GT_STATUS_VOID_RATIO_OUT_OF_RANGE);
  CHECK_STR(gt_mode_name(GT_MODE_STICK), "stick");
  CHECK_STR(gt_mode_name(GT_MODE_SLIDE_PLUS), "slide+");
  CHECK_STR(gt_mode_name(4), "unknown_mode");
  /* A law with a rolling limit: gt_model_regions_roll gives each region's rolling mode too; with
     this curvature k dw exceeds the cap eta_r R |f_n| (default eta_r = 0.1) on part of the circle. */
  const char* law_name[1] = {"law"};
  const char* law_value[1] = {"rolling_limit"};
  gt_model* r = gt_model_create_text(law_name, law_value, 1, NULL, 0);
  CHECK(r != NULL);
  const double curved[6] = {2e-3, 1e-3, -5e-4, -3e-3, 0.3, -0.2};
  int roll[64], rolled = 0;
  CHECK(gt_model_regions_roll(r, curved, from, to, mode, roll, 64, &count) == GT_STATUS_OK);
  for (int k = 0; k < count; ++k) rolled += roll[k] != GT_ROLL_STICK;
  CHECK(rolled > 0);
  CHECK(gt_model_regions_roll(m, curved, from, to, mode, roll, 64, &count) == GT_STATUS_OK);
  for (int k = 0; k < count; ++k) CHECK(roll[k] == GT_ROLL_STICK); /* the paper's law */
  CHECK(gt_model_regions_roll(r, curved, from, to, mode, NULL, 64, &count) == GT_STATUS_OK);
  CHECK_STR(gt_roll_mode_name(GT_ROLL_PLUS), "roll_plus");
  CHECK_STR(gt_roll_mode_name(GT_ROLL_STICK), "roll_stick");
  CHECK_STR(gt_roll_mode_name(3), "unknown_roll_mode");
  gt_model_destroy(r);
  gt_model_destroy(m);
}

/* The CLI's stderr line for `--set name=value`: "shearband: error: <message>". */
static void cli_message(const char* set, char* out, size_t len) {
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "'%s' eval --strain -1e-3,0,0,-1e-3 --curvature 0,0 --set '%s' 2>&1 >/dev/null",
           GT_SHEARBAND_EXE, set);
  out[0] = '\0';
  FILE* p = popen(cmd, "r");
  CHECK(p != NULL);
  if (!p) return;
  if (!fgets(out, (int)len, p)) out[0] = '\0';
  pclose(p);
  out[strcspn(out, "\n")] = '\0';
}

static void test_errors(void) {
  char err[512], cli[600], expected[600];

  /* An unknown name: the CLI's message, with its suggestion. */
  const char* bad_name[] = {"muu"};
  const double one[] = {0.3};
  const char* one_text[] = {"0.3"};
  CHECK(gt_model_create(bad_name, one, 1, err, sizeof err) == NULL);
  CHECK_STR(err, ref_create_error(bad_name, one_text, 1));
  CHECK(strstr(err, "unknown parameter 'muu'") != NULL && strstr(err, "did you mean 'mu'?") != NULL);
  cli_message("muu=0.3", cli, sizeof cli);
  snprintf(expected, sizeof expected, "shearband: error: %s", err);
  CHECK_STR(cli, expected);

  /* A value out of its range. */
  const char* mu[] = {"mu"};
  const double minus_one[] = {-1.0};
  const char* minus_one_text[] = {"-1"};
  CHECK(gt_model_create(mu, minus_one, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "parameter mu = -1 is out of range: the friction coefficient must be finite and >= 0");
  CHECK_STR(err, ref_create_error(mu, minus_one_text, 1));
  cli_message("mu=-1", cli, sizeof cli);
  snprintf(expected, sizeof expected, "shearband: error: %s", err);
  CHECK_STR(cli, expected);
  const double nan_value[] = {NAN};
  CHECK(gt_model_create(mu, nan_value, 1, err, sizeof err) == NULL);
  CHECK(strstr(err, "parameter mu = nan is out of range") == err);

  /* Text that is not a number, an unknown law, law as a number. */
  const char* abc[] = {"abc"};
  CHECK(gt_model_create_text(mu, abc, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "parameter mu: 'abc' is not a number");
  const char* law[] = {"law"};
  const char* nope[] = {"nope"};
  CHECK(gt_model_create_text(law, nope, 1, err, sizeof err) == NULL);
  CHECK_STR(err, ref_create_error(law, nope, 1));
  CHECK(strstr(err, "nope") != NULL);
  CHECK(gt_model_create(law, one, 1, err, sizeof err) == NULL);
  CHECK(strstr(err, "gt_model_create_text") != NULL);

  /* err: truncated to err_len - 1 characters and terminated; NULL or 0 leave it alone. */
  char full[512], small[8];
  CHECK(gt_model_create(mu, minus_one, 1, full, sizeof full) == NULL);
  memset(small, 'x', sizeof small);
  CHECK(gt_model_create(mu, minus_one, 1, small, sizeof small) == NULL);
  CHECK(small[7] == '\0' && strlen(small) == 7 && strncmp(small, full, 7) == 0);
  char tiny[2] = {'x', 'y'};
  CHECK(gt_model_create(mu, minus_one, 1, tiny, 1) == NULL);
  CHECK(tiny[0] == '\0' && tiny[1] == 'y');
  CHECK(gt_model_create(mu, minus_one, 1, tiny, 0) == NULL);
  CHECK(tiny[0] == '\0' && tiny[1] == 'y');
  CHECK(gt_model_create(mu, minus_one, 1, NULL, 100) == NULL);

  /* Null arrays and counts. */
  CHECK(gt_model_create(NULL, one, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "names is NULL with n = 1 parameters");
  CHECK(gt_model_create(mu, NULL, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "values is NULL with n = 1 parameters");
  CHECK(gt_model_create(mu, one, -1, err, sizeof err) == NULL);
  CHECK_STR(err, "the parameter count n = -1 must be >= 0");
  const char* null_name[] = {NULL};
  CHECK(gt_model_create(null_name, one, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "names[0] is NULL");
  const char* null_text[] = {NULL};
  CHECK(gt_model_create_text(mu, null_text, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "values[0] is NULL");
  CHECK(gt_model_create_text(null_name, one_text, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "names[0] is NULL");
  CHECK(gt_model_create_text(NULL, one_text, 1, err, sizeof err) == NULL);
  CHECK_STR(err, "names is NULL with n = 1 parameters");
  gt_model_destroy(NULL);

  /* get_param: numeric names only, null pointers; *value untouched on error. */
  gt_model* m = gt_model_create(NULL, NULL, 0, NULL, 0);
  double v = 42;
  CHECK(gt_model_get_param(m, "law", &v) == GT_STATUS_INVALID_ARGUMENT && v == 42);
  CHECK(gt_model_get_param(m, "nope", &v) == GT_STATUS_INVALID_ARGUMENT && v == 42);
  CHECK(gt_model_get_param(m, NULL, &v) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_get_param(m, "mu", NULL) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_get_param(NULL, "mu", &v) == GT_STATUS_INVALID_ARGUMENT && v == 42);
  CHECK(gt_model_law(NULL) == NULL);

  /* evaluate: states that cannot be evaluated, null pointers. */
  double s[6], J[36];
  double q[6] = {-1e-3, 0, 0, -1e-3, 0, 0};
  CHECK(gt_model_evaluate(m, q, s, J) == GT_STATUS_OK);
  q[4] = INFINITY;
  CHECK(gt_model_evaluate(m, q, s, J) == GT_STATUS_NON_FINITE_INPUT);
  q[4] = NAN;
  CHECK(gt_model_evaluate(m, q, s, NULL) == GT_STATUS_NON_FINITE_INPUT);
  q[4] = 0;
  q[0] = q[3] = -0.1; /* void ratio 0.25 - 1.25 * 0.2 = 0 < 0.103 */
  CHECK(gt_model_evaluate(m, q, s, J) == GT_STATUS_VOID_RATIO_OUT_OF_RANGE);
  CHECK(gt_model_evaluate(NULL, q, s, J) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate(m, NULL, s, J) == GT_STATUS_INVALID_ARGUMENT);
  CHECK(gt_model_evaluate(m, q, NULL, J) == GT_STATUS_INVALID_ARGUMENT);
  gt_model_destroy(m);
}

static void test_status(void) {
  CHECK(gt_abi_version() == GT_ABI_VERSION && GT_ABI_VERSION == 1);
  for (int c = 0; c < GT_STATUS_COUNT; ++c) {
    CHECK_STR(gt_status_message(c), ref_status_message(c));
    CHECK_STR(gt_status_name(c), ref_status_name(c));
    CHECK(strlen(gt_status_message(c)) > 0);
    for (int d = 0; d < c; ++d) CHECK(strcmp(gt_status_message(c), gt_status_message(d)) != 0);
  }
  CHECK_STR(gt_status_name(GT_STATUS_OK), "ok");
  CHECK_STR(gt_status_name(GT_STATUS_NON_FINITE_INPUT), "non_finite_input");
  CHECK_STR(gt_status_name(GT_STATUS_REGION_CAPACITY), "region_capacity");
  CHECK_STR(gt_status_message(GT_STATUS_NON_FINITE_INPUT), "a component of the state q is NaN or infinite");
  const int unknown[] = {-1, GT_STATUS_COUNT, 1000};
  for (int i = 0; i < 3; ++i) {
    CHECK_STR(gt_status_message(unknown[i]), "unknown status code");
    CHECK_STR(gt_status_name(unknown[i]), "unknown_status");
  }
}

int main(void) {
  test_values();
  test_text_parameters();
  test_batch();
  test_workspace();
  test_law_batches();
  test_regions();
  test_errors();
  test_status();
  if (failures) fprintf(stderr, "test_capi: %d checks failed\n", failures);
  else printf("test_capi: all checks passed\n");
  return failures ? 1 : 0;
}
