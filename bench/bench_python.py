#!/usr/bin/env python3
"""The Python module's batch overhead over the C++ batch, measured side by side in one run.

Both time the same gt::Model::evaluate_batch on the same n states (s and J, one thread by
default): the C++ side through the C ABI (gt_model_evaluate_batch of libgtshearband.so by
ctypes, outputs allocated once, outside the timing; one foreign call per batch, ~1 us against the
~10 ms of 10^5 states), the Python side as a user calls it (m.evaluate(q): argument conversion,
output arrays, the GIL released and retaken). Rounds are interleaved and the fastest of each is kept,
so that load from other processes hits both alike. The issue's target: overhead <= 10 % at
n = 10^5.

    PYTHONPATH=build/release/python python3 bench/bench_python.py [--n 100000] [--rounds 7]
    (GT_CAPI_LIB: libgtshearband.so, default build/release/runtime/capi/libgtshearband.so)
"""
import argparse
import ctypes
import os
import sys
import time

BUILD = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "release")
sys.path.insert(0, os.path.join(BUILD, "python"))
import numpy as np  # noqa: E402

import gtshearband  # noqa: E402


def states(n, seed=1):
    """Seeded states of the kind bench_kernels uses: strains ~ 1e-3, R kappa of the same order."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-3e-3, 3e-3, size=(n, 6))
    q[:, 4:] = rng.uniform(-0.4, 0.4, size=(n, 2))
    return q


class CppBatch:
    """The default model's C++ evaluate_batch through the C ABI, timed around one call."""

    def __init__(self):
        lib = ctypes.CDLL(os.environ.get("GT_CAPI_LIB", os.path.join(BUILD, "runtime", "capi", "libgtshearband.so")))
        lib.gt_model_create.restype = ctypes.c_void_p
        lib.gt_model_create.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_size_t]
        lib.gt_model_destroy.argtypes = [ctypes.c_void_p]
        dp = ctypes.POINTER(ctypes.c_double)
        lib.gt_model_evaluate_batch.argtypes = [ctypes.c_void_p, ctypes.c_size_t, dp, dp, dp,
                                                ctypes.POINTER(ctypes.c_int), ctypes.c_int]
        err = ctypes.create_string_buffer(512)
        self.lib, self.m = lib, lib.gt_model_create(None, None, 0, err, 512)
        if not self.m:
            sys.exit(f"bench_python: gt_model_create: {err.value.decode()}")

    def time(self, q, tangent, threads):
        """Wall time [s] of one batch on q (n, 6), outputs allocated before the clock starts."""
        q = np.ascontiguousarray(q, dtype=np.float64)
        n = q.shape[0]
        s, st = np.empty((n, 6)), np.empty(n, dtype=np.intc)
        J = np.empty((n, 6, 6)) if tangent else None
        dp = ctypes.POINTER(ctypes.c_double)
        args = (self.m, n, q.ctypes.data_as(dp), s.ctypes.data_as(dp), J.ctypes.data_as(dp) if tangent else None,
                st.ctypes.data_as(ctypes.POINTER(ctypes.c_int)), threads)
        t0 = time.perf_counter()
        self.lib.gt_model_evaluate_batch(*args)
        return time.perf_counter() - t0

    def __del__(self):
        if getattr(self, "m", None):
            self.lib.gt_model_destroy(self.m)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--no-tangent", action="store_true")
    a = ap.parse_args()
    tangent = not a.no_tangent
    m = gtshearband.Model()
    cpp = CppBatch()
    q = states(a.n)
    _, st = m.evaluate(q[:1000], tangent=False, return_status=True)
    if (st != 0).any():
        sys.exit("bench_python: the seeded states include states that cannot be evaluated")
    m.evaluate(q, tangent=tangent, threads=a.threads)  # warm-up: caches, allocator
    t_cpp, t_py = float("inf"), float("inf")
    for _ in range(a.rounds):
        t_cpp = min(t_cpp, cpp.time(q, tangent, a.threads))
        t0 = time.perf_counter()
        m.evaluate(q, tangent=tangent, threads=a.threads)
        t_py = min(t_py, time.perf_counter() - t0)
    print(f"n = {a.n}, {'s and J' if tangent else 's only'}, threads = {a.threads}, fastest of {a.rounds} rounds")
    print(f"C++ evaluate_batch       {t_cpp * 1e3:10.3f} ms  {t_cpp / a.n * 1e9:8.1f} ns/state")
    print(f"Python Model.evaluate    {t_py * 1e3:10.3f} ms  {t_py / a.n * 1e9:8.1f} ns/state")
    print(f"ratio Python / C++       {t_py / t_cpp:10.4f}  (overhead {100 * (t_py / t_cpp - 1):+.2f} %, target <= 10 %)")

    # The glue alone: states the model rejects at its first check (NaN), so that the evaluation
    # costs next to nothing and the difference is the module's own cost per state, to set
    # against the model's ns/state of whichever implementation of evaluate_point is built.
    bad = np.full((a.n, 6), np.nan)
    g_cpp, g_py = float("inf"), float("inf")
    for _ in range(a.rounds):
        g_cpp = min(g_cpp, cpp.time(bad, tangent, a.threads))
        t0 = time.perf_counter()
        m.evaluate(bad, tangent=tangent, threads=a.threads, return_status=True)
        g_py = min(g_py, time.perf_counter() - t0)
    print(f"glue only (NaN states):  C++ {g_cpp / a.n * 1e9:.1f} ns/state, Python {g_py / a.n * 1e9:.1f} ns/state, "
          f"module overhead {(g_py - g_cpp) / a.n * 1e9:.1f} ns/state")


if __name__ == "__main__":
    main()
