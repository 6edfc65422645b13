#!/usr/bin/python3
"""Writes the seed corpus of fuzz/corpus/ (run from anywhere: /usr/bin/python3 fuzz/make_seeds.py).

fuzz_scene: the project's scenes/*.toml, the same without comments, and a few broken ones.
fuzz_evaluate, fuzz_regions: hand-made states and polynomials in the byte encoding of
fuzz/fuzz_checks.hpp (every value as kind 3, a raw little-endian double, so that it is exact).
The files are deterministic; the fuzzers add theirs to a temporary directory, never here.
"""
import math
import pathlib
import re
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORPUS = ROOT / "fuzz" / "corpus"

LAWS = {"paper": 0, "cohesive": 1, "unknown": 3}
DEFAULTS = dict(R=0.005, k_n=4e7, k_t=4e7, k_s=700.0, k_ns=700.0, mu=0.5, g=0.05, nu0=0.25, chi=0.0, f_c=0.0)
ORDER = ["R", "k_n", "k_t", "k_s", "k_ns", "mu", "g", "nu0", "chi", "f_c"]


def raw(v):
    return bytes([3]) + struct.pack("<d", v)


def model_input(q, law="paper", tangent=True, reduced=True, f_initial=None, **params):
    flags = (0 if tangent else 1) | (0 if reduced else 2) | (LAWS[law] << 2) | (16 if f_initial is not None else 0)
    out = bytes([flags]) + b"".join(raw(v) for v in q)
    p = dict(DEFAULTS, **params)
    out += b"".join(raw(p[k]) for k in ORDER)
    if f_initial is not None:
        out += raw(f_initial)
    return out


def f0(p=None):
    p = dict(DEFAULTS, **(p or {}))
    return -p["g"] * p["k_n"] * p["R"] / (2 * math.pi)


def states():
    d = DEFAULTS
    e22_tangent = -f0() / (2 * d["R"] * d["k_n"])  # contact loss exactly tangent (double root)
    yield "zero_state", model_input([0, 0, 0, 0, 0, 0])
    yield "isotropic_compression", model_input([-2e-3, 0, 0, -2e-3, 0, 0])
    yield "biaxial_compression", model_input([1e-3, 2e-4, -3e-4, -2.5e-3, 0, 0])
    yield "contact_loss_tangent", model_input([-2e-3, 0, 0, e22_tangent, 0, 0])
    yield "region_straddling_zero", model_input([6e-3, 4e-4, 1e-4, -6e-3, 0, 0])
    yield "all_contacts_lost", model_input([1e-2, 0, 0, 1e-2, 0, 0])
    yield "mu0_curvature", model_input([1e-3, 5e-4, -2e-4, -2e-3, 0.1, -0.2], mu=0.0)
    yield "tiny_strains", model_input([1e-12, -3e-13, 7e-13, -2e-12, 1e-10, -3e-10])
    yield "large_strains_curvature", model_input([-1e-1, 2e-2, 1e-2, 5e-2, 4.0, -6.0])
    yield "chi_0.99_curvature", model_input([1e-3, 2e-4, -3e-4, -2.5e-3, 0.3, 0.2], chi=0.99)
    yield "ks_ne_kns_curvature", model_input([1e-3, 2e-4, -3e-4, -2.5e-3, 0.4, -0.3], k_s=100.0, k_ns=1500.0)
    yield "cohesive_tension", model_input([2e-3, 1e-3, -5e-4, 1e-3, 0, 0], law="cohesive", f_c=2000.0)
    yield "general_kernels_no_tangent", model_input([1e-3, 2e-4, -3e-4, -2.5e-3, 0, 0], tangent=False, reduced=False)
    yield "f_initial_g_kn_R", model_input([1e-3, 0, 0, -2e-3, 0.2, 0], f_initial=-0.05 * 4e7 * 0.005)
    yield "unknown_law", model_input([0, 0, 0, 0, 0, 0], law="unknown")
    yield "nu_out_of_range", model_input([0.2, 0, 0, 0.2, 0, 0])
    yield "nan_state", model_input([math.nan, 0, 0, 0, 0, 0])


def trig(c, scale=0):
    return bytes([0]) + b"".join(raw(v) for v in c) + struct.pack("<b", scale)


def polynomials():
    yield "poly_double_roots", trig([1, 0, 0, -1, 0], 7)        # 2 sin^2: double roots at 0, pi
    yield "poly_no_roots", trig([3, 1, 0, 1, 0], -5)
    yield "poly_degree_drop", trig([0.25, 1, 0, 0, 0], 1)
    yield "poly_constant_zero", trig([0, 0, 0, 0, 0])
    yield "poly_four_roots", trig([0.1, 0.2, -0.3, 1, 0.5], 3)
    yield "poly_pair_1e-12", trig([-1 + 1e-24, 0, 0, 0, 1], 0)   # sin 2t = 1 - 1e-24: a close pair
    yield "poly_root_at_zero", trig([-1, 1, 0.5, 0, 0], 2)       # h(0) = 0 exactly
    yield "poly_tiny_sine", trig([-32, -103, 1e-20, 0, 0], 0)    # extremum just below 2 pi
    yield "poly_subnormal", trig([66, 6e-322, 0, 3e-322, 0], 0)


def strip_comments(text):
    out = []
    for line in text.splitlines():
        line = re.sub(r"\s+#.*$", "", line) if not line.lstrip().startswith("#") else ""
        if line.strip():
            out.append(line)
    return "\n".join(out) + "\n"


def scenes():
    for path in sorted((ROOT / "scenes").glob("*.toml")):
        text = path.read_text()
        yield path.stem, text
        yield path.stem + "_stripped", strip_comments(text)
    base = strip_comments((ROOT / "scenes" / "default.toml").read_text())
    yield "broken_syntax", base.replace("[analysis]", "[analysis", 1)
    yield "broken_type", base.replace("k_n = 4.0e7", 'k_n = "4.0e7"', 1)
    yield "broken_range", base.replace("mu = 0.5", "mu = -0.5", 1)
    yield "broken_unknown_key", base.replace("[output]", "[output]\ncolour = true", 1)
    yield "broken_missing_table", base.split("[analysis]")[0]  # a valid scene since keys may be left out
    # short scenes: every other key takes its default (one inline-table line; a default put out of
    # range by the key its range names)
    yield "short_one_line", 'analysis = { scan_from_deg = 50.0, scan_to_deg = 70.0, band = false }\n'
    yield "short_default_out_of_range", "[analysis]\nband_gamma_stop = 5e-4\n"
    yield "sweep_extra", base + '\n[sweep]\nparameter = "nu0"\nvalues = [0.2, 0.3]\nextra = [{ k_ns = 0.0 }]\n'


def write(target, name, data):
    d = CORPUS / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def main():
    for name, text in scenes():
        write("fuzz_scene", name + ".toml", text)
    for name, data in states():
        write("fuzz_evaluate", name, data)
        write("fuzz_regions", "state_" + name, bytes([1]) + data)
    for name, data in polynomials():
        write("fuzz_regions", name, data)


if __name__ == "__main__":
    main()
