"""The Python module gtshearband: values equal to the C++ batch (through the C ABI with ctypes,
which forwards to the same gt::Model::evaluate_batch), shapes, errors, statuses, threads.
Run by ctest with PYTHONPATH at the built module, GT_CAPI_LIB at libgtshearband.so and
GT_SHEARBAND_EXE at the shearband program."""
import ctypes
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import gtshearband

# States in the valid range (void ratio 0.25 + 1.25 (e11 + e22) inside [0.103, 0.442]).
Q = np.array([[-1e-3, 2e-4, -1e-4, -5e-4, 0.0, 0.0],
              [-1e-3, 2e-4, -1e-4, -5e-4, 0.1, -0.05],
              [-2e-3, 1e-3, 5e-4, 1e-3, 0.3, 0.2]])


def random_states(n, seed=1):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-3e-3, 3e-3, size=(n, 6))
    q[:, 4:] = rng.uniform(-0.4, 0.4, size=(n, 2))  # R kappa ~ 2e-3, like the strains
    return q


class CApi:
    """gt/material.h through ctypes: the C++ batch seen from outside the module."""

    def __init__(self, **params):
        self.lib = ctypes.CDLL(os.environ["GT_CAPI_LIB"])
        lib = self.lib
        lib.gt_model_create_text.restype = ctypes.c_void_p
        lib.gt_model_create_text.argtypes = [ctypes.POINTER(ctypes.c_char_p), ctypes.POINTER(ctypes.c_char_p),
                                             ctypes.c_int, ctypes.c_char_p, ctypes.c_size_t]
        lib.gt_model_destroy.argtypes = [ctypes.c_void_p]
        dp = ctypes.POINTER(ctypes.c_double)
        lib.gt_model_evaluate_batch.argtypes = [ctypes.c_void_p, ctypes.c_size_t, dp, dp, dp,
                                                ctypes.POINTER(ctypes.c_int), ctypes.c_int]
        names = (ctypes.c_char_p * len(params))(*[k.encode() for k in params])
        values = (ctypes.c_char_p * len(params))(*[str(v).encode() for v in params.values()])
        err = ctypes.create_string_buffer(512)
        self.m = lib.gt_model_create_text(names, values, len(params), err, 512)
        assert self.m, err.value

    def batch(self, q):
        q = np.ascontiguousarray(q, dtype=np.float64)
        n = q.shape[0]
        s, J, st = np.empty((n, 6)), np.empty((n, 6, 6)), np.empty(n, dtype=np.intc)
        dp = ctypes.POINTER(ctypes.c_double)
        self.lib.gt_model_evaluate_batch(self.m, n, q.ctypes.data_as(dp), s.ctypes.data_as(dp),
                                         J.ctypes.data_as(dp), st.ctypes.data_as(ctypes.POINTER(ctypes.c_int)), 1)
        return s, J, st

    def __del__(self):
        if getattr(self, "m", None):
            self.lib.gt_model_destroy(self.m)


@pytest.mark.parametrize("params", [{}, {"mu": 0.4, "chi": 0.2},
                                    {"law": "cohesive", "f_c": 5.0, "f_initial": "g_kn_R"},
                                    {"law": "rolling_limit", "eta_r": 0.05}, {"law": "hertz_mindlin", "E_p": 7e10}])
def test_values_equal_the_cpp_batch(params):
    q = np.vstack([Q, random_states(50)])
    s_ref, J_ref, st_ref = CApi(**params).batch(q)
    assert (st_ref == 0).all()
    m = gtshearband.Model(**params)
    s, J = m.evaluate(q)
    # Bitwise: the module and the C ABI call the same C++ evaluate_batch on the same doubles.
    assert np.array_equal(s, s_ref) and np.array_equal(J, J_ref)
    for i in range(len(Q)):  # one state: the same numbers as its row of the batch
        s1, J1 = m.evaluate(q[i])
        assert np.array_equal(s1, s_ref[i]) and np.array_equal(J1, J_ref[i])
    if params.get("law") in ("rolling_limit", "hertz_mindlin"):  # issue 22: batch under every law
        many = np.vstack([q] * 6)  # 318 states: chunks of 64 on the pool's threads
        s2, J2 = m.evaluate(many, threads=2)
        assert np.array_equal(s2, np.vstack([s_ref] * 6)) and np.array_equal(J2, np.vstack([J_ref] * 6))
        for i in range(0, len(q), 5):  # every fifth state alone: the bits of its batch row
            s1, J1 = m.evaluate(q[i])
            assert np.array_equal(s1, s_ref[i]) and np.array_equal(J1, J_ref[i])


def test_shapes_and_return_forms():
    m = gtshearband.Model()
    s, J = m.evaluate(Q[1])
    assert s.shape == (6,) and J.shape == (6, 6) and s.dtype == np.float64
    s, J = m.evaluate(Q)
    assert s.shape == (3, 6) and J.shape == (3, 6, 6)
    s_only = m.evaluate(Q, tangent=False)
    assert isinstance(s_only, np.ndarray) and np.array_equal(s_only, s)
    s2, J2, st = m.evaluate(Q, return_status=True)
    assert st.shape == (3,) and (st == 0).all() and np.array_equal(s2, s) and np.array_equal(J2, J)
    s3, st1 = m.evaluate(Q[1], tangent=False, return_status=True)
    assert st1 == 0 and isinstance(st1, int) and np.array_equal(s3, s[1])
    # Lists, ints and non-contiguous arrays are converted; zero states give empty arrays.
    s4, _ = m.evaluate(list(Q[1]))
    assert np.array_equal(s4, s[1])
    wide = np.zeros((3, 12))
    wide[:, ::2] = Q
    assert np.array_equal(m.evaluate(wide[:, ::2], tangent=False), s)
    s0, J0 = m.evaluate(np.zeros((0, 6)))
    assert s0.shape == (0, 6) and J0.shape == (0, 6, 6)
    assert m.evaluate([0, 0, 0, 0, 0, 0], tangent=False).shape == (6,)


@pytest.mark.parametrize("shape", [(5,), (7,), (3, 5), (2, 3, 6), ()])
def test_bad_shapes_raise(shape):
    with pytest.raises(ValueError, match=r"q must have shape \(6,\) or \(n, 6\)"):
        gtshearband.Model().evaluate(np.zeros(shape))


def test_bad_states_raise_or_give_statuses():
    m = gtshearband.Model()
    q = Q.copy()
    q[1, 2] = np.nan
    q[2, 0] = q[2, 3] = 0.2  # void ratio 0.25 + 1.25 * 0.4 = 0.75 > 0.442
    with pytest.raises(ValueError) as e:
        m.evaluate(q)
    assert str(e.value).startswith("state 1 (q = [-0.001, 2e-04, nan, -5e-04, 0.1, -0.05]): ")
    assert gtshearband.status_message(1) in str(e.value) and "non_finite_input" in str(e.value)
    with pytest.raises(ValueError, match="void ratio"):
        m.evaluate(q[2])
    s, J, st = m.evaluate(q, return_status=True)
    assert st.dtype == np.intc and [int(v) for v in st] == [int(gtshearband.Status.ok),
                                                            int(gtshearband.Status.non_finite_input),
                                                            int(gtshearband.Status.void_ratio_out_of_range)]
    assert np.array_equal(s[0], m.evaluate(Q[0], tangent=False))  # the good point is evaluated
    _, st1 = m.evaluate(q[2], tangent=False, return_status=True)
    assert st1 == 2


def test_bad_parameters_raise_the_cli_message():
    with pytest.raises(ValueError) as e:
        gtshearband.Model(mu=-1)
    assert str(e.value) == "parameter mu = -1 is out of range: the friction coefficient must be finite and >= 0"
    with pytest.raises(ValueError, match=r"unknown parameter 'muu' .*did you mean 'mu'\?"):
        gtshearband.Model(muu=0.3)
    with pytest.raises(ValueError, match="parameter mu: 'abc' is not a number"):
        gtshearband.Model(mu="abc")
    with pytest.raises(ValueError, match="nope"):
        gtshearband.Model(law="nope")
    with pytest.raises(TypeError, match="expected a number or a str"):
        gtshearband.Model(mu=[0.4])
    with pytest.raises(TypeError):
        gtshearband.Model(mu=True)
    with pytest.raises(ValueError, match="threads = -1 must be >= 0"):
        gtshearband.Model().evaluate(Q, threads=-1)


def c_create_error(name, text):
    """gt_model_create_text's message for one (name, text) pair ("" when the model is made)."""
    lib = ctypes.CDLL(os.environ["GT_CAPI_LIB"])
    lib.gt_model_create_text.restype = ctypes.c_void_p
    lib.gt_model_create_text.argtypes = [ctypes.POINTER(ctypes.c_char_p), ctypes.POINTER(ctypes.c_char_p),
                                         ctypes.c_int, ctypes.c_char_p, ctypes.c_size_t]
    lib.gt_model_destroy.argtypes = [ctypes.c_void_p]
    err = ctypes.create_string_buffer(512)
    m = lib.gt_model_create_text((ctypes.c_char_p * 1)(name.encode()), (ctypes.c_char_p * 1)(text.encode()), 1, err, 512)
    lib.gt_model_destroy(m)
    return "" if m else err.value.decode()


# One bad value, one message, whichever entry point reads it: a scene, --set, the C ABI and
# Python all go through gt::params_from_text / ModelParams (issue 19). Each value is outside the
# range of one parameter with the others at their defaults.
def one_message_through_scene_cli_c_and_python(name, text, tmp_path):
    """The message of name = text through the C ABI, checked equal through Python, --set and a scene."""
    msg = c_create_error(name, text)
    assert msg.startswith(f"parameter {name} = ")
    with pytest.raises(ValueError) as e:
        gtshearband.Model(**{name: float(text)})
    assert str(e.value) == msg
    exe = os.environ["GT_SHEARBAND_EXE"]
    cli = subprocess.run([exe, "eval", "--set", f"{name}={text}"], capture_output=True, text=True)
    assert (cli.returncode, cli.stderr) == (2, f"shearband: error: {msg}\n")
    scene = tmp_path / "bad.toml"
    scene.write_text(f"[model]\n{name} = {text}\n")
    run = subprocess.run([exe, "run", "--check", str(scene)], capture_output=True, text=True)
    assert (run.returncode, run.stderr) == (2, f"shearband run: error: {scene}, line 2: {msg}\n")
    return msg


@pytest.mark.parametrize("name,text", [("mu", "-1"), ("nu0", "0.9"), ("chi", "1"), ("k_n", "-4e7"), ("R", "0"),
                                       ("f_initial", "5"), ("nu_p", "0.5"), ("eta_r", "-1"), ("E_p", "0")])
def test_one_bad_value_gives_one_message_through_scene_cli_c_and_python(name, text, tmp_path):
    assert "out of range" in one_message_through_scene_cli_c_and_python(name, text, tmp_path)


# A parameter of another law (LAWS.md) under the default law "paper": refused by name, also at its
# default value (0.25 for nu_p), through every entry point alike.
@pytest.mark.parametrize("name,text,law", [("eta_r", "0.2", "rolling_limit"), ("E_p", "1e9", "hertz_mindlin"),
                                           ("nu_p", "0.25", "hertz_mindlin")])
def test_a_parameter_of_another_law_is_refused_through_scene_cli_c_and_python(name, text, law, tmp_path):
    msg = one_message_through_scene_cli_c_and_python(name, text, tmp_path)
    assert msg == f"parameter {name} = {float(text):g} is not used by law paper: it is a parameter of law {law}"


def test_params_dict():
    m = gtshearband.Model(mu=0.4, law="cohesive", f_initial="g_kn_R", R=0.004)
    p = m.params
    assert p["mu"] == 0.4 and p["law"] == "cohesive" and p["R"] == 0.004
    assert p["f_initial"] == -0.05 * 4e7 * 0.004  # -g k_n R of the final R, as scenes resolve it
    # every parameter but those of the other laws (eta_r: rolling_limit; E_p, nu_p: hertz_mindlin)
    assert set(p) == set(gtshearband.parameter_names) - {"eta_r", "E_p", "nu_p"}
    assert gtshearband.Model(f_initial="printed").params["f_initial"] == gtshearband.Model().params["f_initial"]
    assert gtshearband.Model(f_initial=-3).params["f_initial"] == -3.0
    assert "mu=0.4" in repr(m) and "law='cohesive'" in repr(m)


def test_threads_do_not_change_results():
    m = gtshearband.Model()
    q = random_states(200, seed=2)
    s1, J1 = m.evaluate(q, threads=1)
    for threads in (0, 2, 3):
        s, J = m.evaluate(q, threads=threads)
        assert np.array_equal(s, s1) and np.array_equal(J, J1)


def test_threads_from_python_threads_at_once_and_after_fork():
    # The batch's worker pool is the process's: Python threads calling at once share it, and a
    # forked child (which has none of its parent's threads) makes its own. The same bytes as
    # one thread everywhere; the child is ended by SIGALRM if it hangs (exit status not 0).
    m = gtshearband.Model()
    q = random_states(1000, seed=4)
    s1, J1 = m.evaluate(q, threads=1)
    same = []

    def user(threads):
        for _ in range(10):
            s, J = m.evaluate(q, threads=threads)
            same.append(np.array_equal(s, s1) and np.array_equal(J, J1))

    users = [threading.Thread(target=user, args=(t,)) for t in (2, 3)]
    for t in users:
        t.start()
    user(2)
    for t in users:
        t.join()
    assert len(same) == 30 and all(same)
    pid = os.fork()
    if pid == 0:
        signal.alarm(60)
        s, J = m.evaluate(q, threads=2)
        os._exit(0 if np.array_equal(s, s1) and np.array_equal(J, J1) else 1)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0


def test_the_gil_is_released_during_a_batch():
    # A Python thread records time stamps; holding the GIL, evaluate() would let none of them
    # fall inside the call. (Correctness, not speed: any positive count passes.)
    m = gtshearband.Model()
    q = random_states(30000, seed=3)
    ticks, stop, started = [], threading.Event(), threading.Event()

    def ticker():
        started.set()
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)

    t = threading.Thread(target=ticker)
    t.start()
    started.wait()
    t0 = time.perf_counter()
    m.evaluate(q, threads=1)
    t1 = time.perf_counter()
    stop.set()
    t.join()
    assert any(t0 < x < t1 for x in ticks)


def test_status_codes_and_messages():
    assert gtshearband.status_name(0) == "ok"
    assert gtshearband.status_message(1) == "a component of the state q is NaN or infinite"
    assert gtshearband.status_name(6) == "region_capacity"
    assert gtshearband.status_message(99) == "unknown status code"
    assert gtshearband.status_name(-1) == "unknown_status"
    assert [int(s) for s in gtshearband.Status.__members__.values()] == list(range(7))


def test_regions_cover_the_circle():
    r = gtshearband.Model().regions(Q[2])
    assert len(r) > 1 and r[0][0] >= 0
    assert all(a[1] == b[0] for a, b in zip(r, r[1:]))  # adjacent, no gaps
    # One full turn: the last boundary is the first plus 2 pi in double, to a few ulps of that sum.
    assert abs(r[-1][1] - (r[0][0] + 2 * np.pi)) <= 4 * np.spacing(r[0][0] + 2 * np.pi)
    assert all(mode in ("none", "slide+", "slide-", "stick") for _, _, mode in r)


def test_regions_rolling_limit():
    # A law with a rolling limit: (from, to, mode, roll); with this curvature k dw exceeds the cap
    # eta_r R |f_n| (default eta_r = 0.1) on part of the circle.
    q = np.array([2e-3, 1e-3, -5e-4, -3e-3, 0.3, -0.2])
    r = gtshearband.Model(law="rolling_limit").regions(q)
    assert all(len(x) == 4 for x in r)
    assert {x[3] for x in r} <= {"roll_stick", "roll_plus", "roll_minus"}
    assert any(x[3] != "roll_stick" for x in r)
    assert all(len(x) == 3 for x in gtshearband.Model().regions(q))  # the paper's law: as before


def test_docstrings():
    for f in (gtshearband.Model, gtshearband.Model.evaluate, gtshearband.Model.regions, gtshearband.status_message,
              gtshearband.Model.largest_overlap, gtshearband.Model.overlap_warning_text):
        assert f.__doc__ and len(f.__doc__) > 40


# A small run of the shearband program (the tiny scene of tests/support/files.hpp), for the
# validity measure as the C++ side computes it.
TINY = """[model]
law = "{law}"
[analysis]
scan_from_deg = 50.0
scan_to_deg = 70.0
scan_step_deg = 10.0
path_dgamma = 2.0e-3
onset_tol = 1.0e-6
inclination_tol_deg = 0.1
band_dgamma = 0.02
band_gamma_stop = 0.3
profile_points = 21
overlap_warning = 0.1
polar = false
[output]
plots = false
"""


def read_rows(path):
    import csv
    with open(path) as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("law", ["paper", "hertz_mindlin"])
def test_largest_overlap_is_the_cpp_validity_measure(law, tmp_path):
    scene = tmp_path / "tiny.toml"
    scene.write_text(TINY.format(law=law))
    out = tmp_path / "out"
    run = subprocess.run([os.environ["GT_SHEARBAND_EXE"], "run", str(scene), "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    m = gtshearband.Model(law=law)
    # The homogeneous path: each row's overlap_over_R (the CSV prints every digit) at its state.
    path = read_rows(out / "homogeneous_path.csv")
    q = np.array([[float(r["e11"]), 0, 0, float(r["e22"]), 0, 0] for r in path])
    over, theta = m.largest_overlap(q)
    assert over.shape == theta.shape == (len(path),) and len(path) > 10
    assert np.array_equal(over, [float(r["overlap_over_R"]) for r in path])
    assert ((theta >= 0) & (theta < np.pi)).all()
    # The band's last step: the largest over the final profile's states (sheared, e12 != e21).
    profile = read_rows(out / "profile.csv")
    qp = np.array([[float(r[k]) for k in ("e11", "e12", "e21", "e22", "k1", "k2")] for r in profile])
    assert np.abs(qp[:, 1] - qp[:, 2]).max() > 0
    band = read_rows(out / "band_evolution.csv")
    assert m.largest_overlap(qp)[0].max() == float(band[-1]["overlap_over_R"])
    one, th = m.largest_overlap(qp[0])  # a single state: two floats
    assert isinstance(one, float) and one == m.largest_overlap(qp)[0][0] and isinstance(th, float)
    # At q = 0: the linear law's -f_initial/(k_n R) = g/(2 pi) (k_n, R, g at their defaults and
    # f_initial as printed); the Hertz overlap is another number (LAWS.md 2's delta0, not k_n's).
    o0, _ = m.largest_overlap(np.zeros(6))
    if law == "paper":
        assert o0 == pytest.approx(0.05 / (2 * np.pi), rel=1e-15)  # rounding of f_initial/(k_n R)
    else:
        assert abs(o0 - 0.05 / (2 * np.pi)) > 1e-3 * o0
    # The warning the run printed is the module's text for the summary's numbers.
    import json
    v = json.loads((out / "summary.json").read_text())["validity"]
    text = m.overlap_warning_text(v["max_overlap_over_R"], v["gamma_at_max_overlap"], v["overlap_warning"],
                                  v["first_gamma_over_overlap_warning"])
    assert text and "shearband: warning: " + text + "\n" in run.stderr
    assert ("delta0 - du_n (Hertz" in text) == (law == "hertz_mindlin")
    assert m.overlap_warning_text(v["max_overlap_over_R"], v["gamma_at_max_overlap"], 0.0, 0.1) == ""


def test_largest_overlap_shapes():
    with pytest.raises(ValueError, match=r"q must have shape \(6,\) or \(n, 6\)"):
        gtshearband.Model().largest_overlap(np.zeros(5))
    over, theta = gtshearband.Model().largest_overlap(np.zeros((0, 6)))
    assert over.shape == theta.shape == (0,)
