"""Bad input to examples/fenicsx/biaxial.py: an unknown key, a value out of range, a value the
example does not implement, a bad [model] value and a bad --threads are each refused with exit
code 2 and a message naming the key (or option) and the value, and nothing is written.

    python3 tests/fenicsx/test_bad_input.py
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BIAXIAL = os.path.join(HERE, "..", "..", "examples", "fenicsx", "biaxial.py")

CASES = [  # (scene text, extra arguments, what the message must contain)
    ("[loading]\nstrain_rate = 0.1\n", [], "[loading] unknown key 'strain_rate'"),
    ("[specimen]\nh = 30.0\n", [], "[specimen] h = 30.0 is out of range: allowed (0, min(W, H)] = (0, 10]"),
    ("[loading]\ncontrol = \"arc_length\"\n", [], "[loading] control = \"arc_length\" is not supported by this example"),
    ("[loading]\nsolver = \"gmres_amg\"\n", [], "[loading] solver = \"gmres_amg\" is not supported"),
    ("[specimen]\nimperfection = \"random\"\n", [], "[specimen] imperfection = \"random\" is not supported"),
    ("[loading]\nsolver = \"gamg\"\n", [], "[loading] solver = \"gamg\" is not supported"),
    ("[specimen]\nimperfection = \"eigenmode\"\n", [], "[specimen] imperfection = \"eigenmode\" is not supported"),
    ("[output]\neigenvalues = 6\n", [], "[output] eigenvalues = 6 is not supported by this example"),
    ("[output]\neigenvalues = 51\n", [], "[output] eigenvalues = 51 is out of range: allowed [0, 50]"),
    ("[loading]\nvoid_ratio_limit = \"clamp\"\n", [], "[loading] void_ratio_limit = \"clamp\" is not supported"),
    ("[model]\nnu0 = 0.9\n", [], "nu0"),
    ("[model]\nmu = -1.0\n", [], "mu"),
    ("[output]\nvtu_every = 1.5\n", [], "[output] vtu_every must be an integer in [0, 1000000]"),
    ("[output]\noverlap_warning = 2.5\n", [], "[output] overlap_warning = 2.5 is out of range"),
    ("", ["--threads", "-1"], "--threads = -1 must be >= 0"),
]


def main():
    failed = 0
    for text, extra, expected in CASES:
        with tempfile.TemporaryDirectory() as d:
            scene, out = os.path.join(d, "scene.toml"), os.path.join(d, "out")
            with open(scene, "w") as f:
                f.write(text)
            r = subprocess.run([sys.executable, BIAXIAL, scene, "--out", out, *extra], capture_output=True, text=True)
            msg = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
            good = r.returncode == 2 and expected in msg and not os.path.exists(out)
            print(("ok    " if good else "FAILED") + f" {text.strip() or ' '.join(extra)!r}: exit {r.returncode}: {msg}")
            failed += not good
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
