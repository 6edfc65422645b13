/* The material-point model through a C ABI (C99 and C++): what a finite-element code in C,
   Fortran (bind(C)) or another language calls at every quadrature point. It wraps
   gt::Model::evaluate_point and evaluate_batch of gt/model.hpp; no exception crosses it.

   q = (eps11, eps12, eps21, eps22, kappa1, kappa2), s = (sigma11, sigma12, sigma21, sigma22,
   mu1, mu2), J[6*i + j] = ds_i/dq_j (row-major). Parameters by the names of the CLI's --set:
   R k_n k_t k_s k_ns mu g nu0 chi f_initial f_c law (MODEL.md section 2).

   Functions returning int return GT_STATUS_OK (0) or a status code; anything but GT_STATUS_OK
   leaves s and J unspecified. A gt_model is immutable: one may be shared by threads. */
#ifndef GT_MATERIAL_H
#define GT_MATERIAL_H

#include <stddef.h>

#if defined(_WIN32)
#if defined(GT_CAPI_BUILDING)
#define GT_API __declspec(dllexport)
#else
#define GT_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define GT_API __attribute__((visibility("default")))
#else
#define GT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this ABI: incremented when a function changes or disappears. */
#define GT_ABI_VERSION 1
GT_API int gt_abi_version(void);

/* Outcome of an evaluation; the numbers equal gt::Status's and never change. */
enum {
  GT_STATUS_OK = 0,
  GT_STATUS_NON_FINITE_INPUT = 1,        /* a component of q is NaN or +-inf */
  GT_STATUS_VOID_RATIO_OUT_OF_RANGE = 2, /* the void ratio (3.25) outside the range of (3.23) */
  GT_STATUS_RESPONSE_OVERFLOW = 3,       /* s, J or a boundary function not finite in double */
  GT_STATUS_ITERATION_LIMIT = 4,         /* a bounded loop of the root finder reached its bound */
  GT_STATUS_INVALID_ARGUMENT = 5,        /* a null pointer where one is required, a bad count */
  GT_STATUS_REGION_CAPACITY = 6,         /* more regions than the caller's arrays hold */
  GT_STATUS_COUNT = 7
};
/* One sentence for a log line; "unknown status code" for a number that is none of the above. */
GT_API const char* gt_status_message(int status);
/* The code's name: "ok", "non_finite_input", ...; "unknown_status" for an unknown number. */
GT_API const char* gt_status_name(int status);

/* Contact modes of the regions on the circle of contact directions (gt::Mode's numbers). */
enum { GT_MODE_NONE = 0, GT_MODE_SLIDE_PLUS = 1, GT_MODE_SLIDE_MINUS = 2, GT_MODE_STICK = 3 };
GT_API const char* gt_mode_name(int mode); /* "none", "slide+", "slide-", "stick" */

typedef struct gt_model gt_model;

/* A model from n numeric parameters (names[i] = values[i]; the paper's defaults for the rest;
   names and values may be NULL when n = 0). NULL on error, with the CLI's message (an unknown
   name, a value out of its range) in err, truncated to err_len - 1 characters and always
   terminated when err_len > 0; err may be NULL. `law` is text: see gt_model_create_text. */
GT_API gt_model* gt_model_create(const char* const* names, const double* values, int n, char* err,
                                 size_t err_len);
/* The same with the values as text, as the CLI reads them: numbers ("0.4", "+1e-3", "nan"
   parse and then fail their range check), law = "paper" | "cohesive" | ..., and f_initial =
   "printed" ((3.2) as printed: -g k_n R / (2 pi), the default), "g_kn_R" (-g k_n R, from the
   final g, k_n and R whatever the order) or a number. */
GT_API gt_model* gt_model_create_text(const char* const* names, const char* const* values, int n,
                                      char* err, size_t err_len);
GT_API void gt_model_destroy(gt_model* m); /* m may be NULL */

/* A numeric parameter of m by its name (f_initial: as resolved) into *value; returns
   GT_STATUS_OK or GT_STATUS_INVALID_ARGUMENT (NULL pointer, `law` or an unknown name). */
GT_API int gt_model_get_param(const gt_model* m, const char* name, double* value);
/* The name of the contact-law set of m ("paper", ...); NULL when m is NULL. */
GT_API const char* gt_model_law(const gt_model* m);

/* q[6] in, s[6] out, J[36] row-major ds_i/dq_j or NULL (not computed); returns 0 or a status. */
GT_API int gt_model_evaluate(const gt_model* m, const double* q, double* s, double* J);

/* n points: q[6 n] in, s[6 n] out, J[36 n] or NULL, status[n] (one per point) or NULL.
   threads: 1 the calling thread, 0 all hardware threads, k > 1 at most that many (one per 64
   points, and no more than the CPUs the process may run on). Results are bitwise
   equal to n gt_model_evaluate calls whatever the thread count. Returns GT_STATUS_OK when every
   point is ok, else the status of the first point (in index order) that is not. */
GT_API int gt_model_evaluate_batch(const gt_model* m, size_t n, const double* q, double* s, double* J,
                                   int* status, int threads);

/* The contact-mode regions of state q, [from[i], to[i]) in rad with mode[i] (GT_MODE_...),
   covering [0, 2 pi); a region may straddle 0 (to > 2 pi). *count receives the number of regions
   (also when it exceeds capacity, then GT_STATUS_REGION_CAPACITY is returned). */
GT_API int gt_model_regions(const gt_model* m, const double* q, double* from, double* to, int* mode,
                            int capacity, int* count);

/* Warm-start memory for n material points (point i: index i), for consecutive states of the
   same points (load steps, Newton iterations). Created empty: the first call at each point is
   cold. NULL when n = 0 or memory is short. One point's memory must not be used by two threads
   at once (different points may be). */
typedef struct gt_workspace gt_workspace;
GT_API gt_workspace* gt_workspace_create(size_t n);
GT_API void gt_workspace_destroy(gt_workspace* ws); /* ws may be NULL */
GT_API size_t gt_workspace_size(const gt_workspace* ws); /* n; 0 when ws is NULL */
GT_API void gt_workspace_reset(gt_workspace* ws);        /* every point cold again */

/* gt_model_evaluate at point `index` of ws (index < gt_workspace_size(ws)). */
GT_API int gt_model_evaluate_ws(const gt_model* m, gt_workspace* ws, size_t index, const double* q, double* s,
                                double* J);
/* gt_model_evaluate_batch with point i warm-started from ws point i (n <= gt_workspace_size). */
GT_API int gt_model_evaluate_batch_ws(const gt_model* m, gt_workspace* ws, size_t n, const double* q, double* s,
                                      double* J, int* status, int threads);

#ifdef __cplusplus
}
#endif

#endif /* GT_MATERIAL_H */
