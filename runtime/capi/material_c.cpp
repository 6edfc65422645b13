// The C ABI of gt/material.h over gt::Model's material-point API (gt/model.hpp). Every entry
// point catches everything: no exception crosses the ABI.
#include "gt/material.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/text.hpp"

// The numbers of the C enums are gt::Status's and gt::Mode's: checked here, at compile time.
static_assert(GT_STATUS_OK == static_cast<int>(gt::Status::ok));
static_assert(GT_STATUS_NON_FINITE_INPUT == static_cast<int>(gt::Status::non_finite_input));
static_assert(GT_STATUS_VOID_RATIO_OUT_OF_RANGE == static_cast<int>(gt::Status::void_ratio_out_of_range));
static_assert(GT_STATUS_RESPONSE_OVERFLOW == static_cast<int>(gt::Status::response_overflow));
static_assert(GT_STATUS_ITERATION_LIMIT == static_cast<int>(gt::Status::iteration_limit));
static_assert(GT_STATUS_INVALID_ARGUMENT == static_cast<int>(gt::Status::invalid_argument));
static_assert(GT_STATUS_REGION_CAPACITY == static_cast<int>(gt::Status::region_capacity));
static_assert(GT_STATUS_COUNT == gt::kStatusCount);
static_assert(GT_MODE_NONE == static_cast<int>(gt::Mode::none));
static_assert(GT_MODE_SLIDE_PLUS == static_cast<int>(gt::Mode::slide_plus));
static_assert(GT_MODE_SLIDE_MINUS == static_cast<int>(gt::Mode::slide_minus));
static_assert(GT_MODE_STICK == static_cast<int>(gt::Mode::stick));

struct gt_model {
  gt::Model model;
};

struct gt_workspace {
  std::size_t n = 0;
  std::unique_ptr<gt::Workspace[]> points;
};

namespace {

constexpr int kInvalid = GT_STATUS_INVALID_ARGUMENT;

void write_error(char* err, std::size_t err_len, const std::string& message) {
  if (!err || err_len == 0) return;
  const std::size_t k = std::min(message.size(), err_len - 1);
  std::memcpy(err, message.data(), k);
  err[k] = '\0';
}

// A model from (name, text) pairs, or null with the message in err.
gt_model* create(const std::vector<std::pair<std::string, std::string>>& pairs, char* err, std::size_t err_len) {
  try {
    auto* m = new gt_model{gt::Model(gt::params_from_text(pairs))};  // validates
    write_error(err, err_len, "");
    return m;
  } catch (const std::exception& e) {
    write_error(err, err_len, e.what());
  } catch (...) {
    write_error(err, err_len, "unknown error");
  }
  return nullptr;
}

// Checks the arrays of a create call; "" when they are usable.
std::string check_arrays(const void* names, const void* values, int n) {
  if (n < 0) return "the parameter count n = " + std::to_string(n) + " must be >= 0";
  if (n > 0 && !names) return "names is NULL with n = " + std::to_string(n) + " parameters";
  if (n > 0 && !values) return "values is NULL with n = " + std::to_string(n) + " parameters";
  return "";
}

// The create calls: checks the arrays, then text_of(i, text) gives pair i's value as text (or a
// message, which fails the call); then create().
template <class TextOf>
gt_model* create_from(const char* const* names, const void* values, int n, char* err, std::size_t err_len,
                      TextOf text_of) {
  try {
    if (const std::string bad = check_arrays(names, values, n); !bad.empty()) {
      write_error(err, err_len, bad);
      return nullptr;
    }
    std::vector<std::pair<std::string, std::string>> pairs;
    for (int i = 0; i < n; ++i) {
      std::string text, bad = names[i] ? text_of(i, text) : "names[" + std::to_string(i) + "] is NULL";
      if (!bad.empty()) {
        write_error(err, err_len, bad);
        return nullptr;
      }
      pairs.emplace_back(names[i], std::move(text));
    }
    return create(pairs, err, err_len);
  } catch (...) {  // bad_alloc while building the pairs
    write_error(err, err_len, "out of memory");
    return nullptr;
  }
}

int status(gt::Status s) { return static_cast<int>(s); }

}  // namespace

extern "C" {

int gt_abi_version(void) { return GT_ABI_VERSION; }

const char* gt_status_message(int s) { return gt::status_message(static_cast<gt::Status>(s)); }
const char* gt_status_name(int s) { return gt::status_name(static_cast<gt::Status>(s)); }

const char* gt_mode_name(int mode) {
  if (mode < GT_MODE_NONE || mode > GT_MODE_STICK) return "unknown_mode";
  return gt::mode_name(static_cast<gt::Mode>(mode));
}

const char* gt_roll_mode_name(int roll) {
  if (roll < GT_ROLL_STICK || roll > GT_ROLL_MINUS) return "unknown_roll_mode";
  return gt::roll_mode_name(static_cast<gt::RollMode>(roll));
}

gt_model* gt_model_create(const char* const* names, const double* values, int n, char* err, size_t err_len) {
  return create_from(names, values, n, err, err_len, [&](int i, std::string& text) -> std::string {
    if (std::strcmp(names[i], "law") == 0) return "parameter law is text: give it to gt_model_create_text";
    text = gt::format_double(values[i]);
    return {};
  });
}

gt_model* gt_model_create_text(const char* const* names, const char* const* values, int n, char* err,
                               size_t err_len) {
  return create_from(names, values, n, err, err_len, [&](int i, std::string& text) -> std::string {
    if (!values[i]) return "values[" + std::to_string(i) + "] is NULL";
    text = values[i];
    return {};
  });
}

void gt_model_destroy(gt_model* m) { delete m; }

int gt_model_get_param(const gt_model* m, const char* name, double* value) {
  if (!m || !name || !value) return kInvalid;
  try {
    *value = m->model.params().get(name);
    return GT_STATUS_OK;
  } catch (...) {
    return kInvalid;
  }
}

const char* gt_model_law(const gt_model* m) { return m ? m->model.params().law.c_str() : nullptr; }

int gt_model_evaluate(const gt_model* m, const double* q, double* s, double* J) {
  if (!m) return kInvalid;
  return status(m->model.evaluate_point(q, s, J));
}

int gt_model_evaluate_batch(const gt_model* m, size_t n, const double* q, double* s, double* J, int* st,
                            int threads) {
  return gt_model_evaluate_batch_ws(m, nullptr, n, q, s, J, st, threads);
}

int gt_model_regions(const gt_model* m, const double* q, double* from, double* to, int* mode, int capacity,
                     int* count) {
  return gt_model_regions_roll(m, q, from, to, mode, nullptr, capacity, count);
}

int gt_model_regions_roll(const gt_model* m, const double* q, double* from, double* to, int* mode, int* roll,
                          int capacity, int* count) {
  if (!m || !q || !count || capacity < 0 || (capacity > 0 && (!from || !to || !mode))) return kInvalid;
  // The regions land in gt::Region's layout first: a stack buffer, or the heap when the caller
  // asks for more than it holds and the state needs more.
  constexpr int kStack = 128;
  gt::Region stack[kStack];
  double s[6];
  gt::RegionBuffer buf{stack, std::min(capacity, kStack), 0};
  gt::Status r = m->model.evaluate_point(q, s, nullptr, &buf);
  std::vector<gt::Region> heap;
  if (r == gt::Status::region_capacity && buf.count <= capacity) {
    try {
      heap.resize(static_cast<std::size_t>(buf.count));
    } catch (...) {
      return status(gt::Status::region_capacity);
    }
    buf = gt::RegionBuffer{heap.data(), buf.count, 0};
    r = m->model.evaluate_point(q, s, nullptr, &buf);
  }
  *count = buf.count;
  if (r != gt::Status::ok) return status(r);
  for (int i = 0; i < buf.count; ++i) {
    from[i] = buf.data[i].from;
    to[i] = buf.data[i].to;
    mode[i] = static_cast<int>(buf.data[i].mode);
    if (roll) roll[i] = static_cast<int>(buf.data[i].roll);
  }
  return GT_STATUS_OK;
}

gt_workspace* gt_workspace_create(size_t n) {
  if (n == 0) return nullptr;
  auto* ws = new (std::nothrow) gt_workspace;
  if (!ws) return nullptr;
  ws->points.reset(new (std::nothrow) gt::Workspace[n]());  // value-initialised: empty
  if (!ws->points) {
    delete ws;
    return nullptr;
  }
  ws->n = n;
  return ws;
}

void gt_workspace_destroy(gt_workspace* ws) { delete ws; }

size_t gt_workspace_size(const gt_workspace* ws) { return ws ? ws->n : 0; }

void gt_workspace_reset(gt_workspace* ws) {
  if (ws) std::fill(ws->points.get(), ws->points.get() + ws->n, gt::Workspace{});
}

int gt_model_evaluate_ws(const gt_model* m, gt_workspace* ws, size_t index, const double* q, double* s, double* J) {
  if (!m || !ws || index >= ws->n) return kInvalid;
  return status(m->model.evaluate_point(q, s, J, nullptr, nullptr, &ws->points[index]));
}

int gt_model_evaluate_batch_ws(const gt_model* m, gt_workspace* ws, size_t n, const double* q, double* s, double* J,
                               int* st, int threads) {
  if (!m || (ws && n > ws->n)) return kInvalid;
  gt::Batch b;
  b.n = n;
  b.q = q;
  b.s = s;
  b.J = J;
  b.status_code = st;  // the same numbers as gt::Status (asserted above)
  b.ws = ws ? ws->points.get() : nullptr;
  b.threads = threads;
  return status(m->model.evaluate_batch(b));
}

}  // extern "C"
