"""The shearband-fe scene (scenes/fe_default.toml) as this example reads it.

Every key of shearband-fe's scene is known here with its default and range (runtime/fe/fe_scene.cpp);
an unknown key, a wrong type or a value out of range is refused with the key, the value and the
range, and so is a value the example does not implement (the arc-length controls, GMRES + AMG or
GAMG, the random and eigenmode imperfections, a void-ratio limit other than "stop", the tangent's
eigenvalues: gtshearband.Model or this host has no such option).
[model] goes to gtshearband.Model(**model), which checks it with the CLI's messages.
"""
import math
import re
import tomllib


class SceneError(ValueError):
    """A scene that cannot be run: the message names the key, the value and the allowed range."""


def _number(lo, hi, lo_open=False):
    def check(v, _t):
        ok = (v > lo if lo_open else v >= lo) and v <= hi
        return ok, ("(" if lo_open else "[") + f"{lo:g}, {hi:g}]"
    return float, check


def _integer(lo, hi):
    return int, lambda v, _t: (lo <= v <= hi, f"[{lo}, {hi}]")


def _unsupported(shown, supported):
    """A value shearband-fe accepts and this example does not run."""
    raise SceneError(f"= {shown} is not supported by this example (supported: {supported}; shearband-fe runs it)")


def _choice(*allowed, supported=None):
    """allowed: shearband-fe's values; supported: those this example runs (default: all)."""
    sup = supported or allowed

    def check(v, _t):
        if v in allowed and v not in sup:
            _unsupported(f'"{v}"', ", ".join(f'"{s}"' for s in sup))
        return v in allowed, ", ".join(f'"{a}"' for a in allowed)
    return str, check


def _off_only(lo, hi):
    """An integer key of shearband-fe whose feature this example does not have: only 0 (off) runs."""
    def check(v, _t):
        if lo <= v <= hi and v != 0:
            _unsupported(v, "0")
        return lo <= v <= hi, f"[{lo}, {hi}]"
    return int, check


def _boolean():
    return bool, lambda v, _t: (True, "true or false")


# (key, default, (type, check)); the checks see the table so far (W before h, strain_max before
# strain_step), as shearband-fe's depends_on.
SPECIMEN = [
    ("W", 10.0, _number(0, 1e4, True)),
    ("H", 20.0, _number(0, 1e4, True)),
    ("h", 1.0, (float, lambda v, t: (0 < v <= min(t["W"], t["H"]) and t["W"] / v * (t["H"] / v) <= 4e6,
                                     f"(0, min(W, H)] = (0, {min(t['W'], t['H']):g}]"))),
    ("u_degree", 2, _integer(1, 4)),
    ("omega_degree", 2, _integer(1, 4)),
    ("platens", "smooth", _choice("smooth", "rough")),
    ("imperfection", "weak_zone", _choice("weak_zone", "random", "none", "eigenmode", supported=("weak_zone", "none"))),
    ("weak_dnu0", 0.02, _number(0.0, 0.2)),
    ("weak_x", 0.0, (float, lambda v, t: (0 <= v <= t["W"], f"[0, W] = [0, {t['W']:g}]"))),
    ("weak_y", 10.0, (float, lambda v, t: (0 <= v <= t["H"], f"[0, H] = [0, {t['H']:g}]"))),
    ("weak_radius", 1.5, _number(0, 1e4, True)),
    ("seed", 1, _integer(0, 2147483647)),
    ("random_levels", 8, _integer(1, 64)),
]
LOADING = [
    ("strain_max", 0.30, _number(1e-8, 0.5)),
    ("strain_step", 0.005, (float, lambda v, t: (0 < v <= t["strain_max"] and t["strain_max"] / v <= 1e5,
                                                 f"(0, strain_max] = (0, {t['strain_max']:g}]"))),
    ("max_cuts", 3, _integer(0, 30)),
    ("lateral", "initial", _choice("initial")),
    ("solver", "mumps", _choice("mumps", "gmres_amg", "gamg", supported=("mumps",))),
    ("newton_rtol", 1e-10, _number(1e-15, 1e-3)),
    ("newton_max", 25, _integer(1, 200)),
    ("stop_after_band", True, _boolean()),
    ("steps_after_band", 2, _integer(0, 100000)),
    ("void_ratio_limit", "stop", _choice("stop", "extrapolate", "clamp", supported=("stop",))),
    ("control", "displacement", _choice("displacement", "auto", "arc_length", supported=("displacement",))),
    ("arc_steps_max", 200, _integer(1, 100000)),
]
OUTPUT = [
    ("name", "fe_default", (str, lambda v, _t: (re.fullmatch(r"[A-Za-z0-9._-]+", v) is not None and v not in (".", ".."),
                                                "a directory name of letters, digits, '.', '_', '-'"))),
    ("plots", True, _boolean()),
    ("vtu_every", 10, _integer(0, 1000000)),  # here: an XDMF time step every this many steps
    ("picture_count", 3, _integer(1, 20)),
    # as shearband-fe: 2 R puts two centres together
    ("overlap_warning", 0.1, _number(0.0, 2.0)),
    ("eigenvalues", 0, _off_only(0, 50)),  # shearband-fe's eigen-analysis of the tangent
]
TABLES = {"specimen": SPECIMEN, "loading": LOADING, "output": OUTPUT}


def _kind_ok(value, kind):
    if kind is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind is int:
        return isinstance(value, int) and not isinstance(value, bool)
    return isinstance(value, kind)


def _read_table(name, given, fields, source):
    out = {k: d for k, d, _ in fields}
    known = [k for k, _, _ in fields]
    for k in given:
        if k not in known:
            raise SceneError(f"{source}: [{name}] unknown key '{k}' (allowed: {', '.join(known)})")
    for k, _, (kind, check) in fields:
        if k not in given:
            continue
        v = given[k]
        if not _kind_ok(v, kind):
            try:
                allowed = check(out[k], out)[1]
            except SceneError:
                allowed = None
            kind_text = {float: "a number", int: "an integer", bool: "true or false", str: "a string"}[kind]
            raise SceneError(f"{source}: [{name}] {k} must be {kind_text}" + (f" in {allowed}" if kind is not bool else ""))
        v = float(v) if kind is float else v
        if kind is float and not math.isfinite(v):
            raise SceneError(f"{source}: [{name}] {k} = {v} is not finite")
        out[k] = v
    for k, _, (kind, check) in fields:  # after all are read: ranges may depend on other keys
        try:
            ok, allowed = check(out[k], out)
        except SceneError as e:
            raise SceneError(f"{source}: [{name}] {k} {e}") from None
        if not ok:
            raise SceneError(f"{source}: [{name}] {k} = {out[k]!r} is out of range: allowed {allowed}")
    return out


def load_scene(path):
    """The scene at path as {"description", "model", "specimen", "loading", "output"}, checked."""
    try:
        with open(path, "rb") as f:
            root = tomllib.load(f)
    except OSError as e:
        raise SceneError(f"{path}: cannot read the scene file ({e.strerror})") from None
    except tomllib.TOMLDecodeError as e:
        raise SceneError(f"{path}: TOML syntax error: {e}") from None
    allowed = ["description", "model", "specimen", "loading", "output"]
    for k, v in root.items():
        if k not in allowed:
            raise SceneError(f"{path}: unknown top-level key '{k}' (allowed: {', '.join(allowed)})")
        if k != "description" and not isinstance(v, dict):
            raise SceneError(f"{path}: '{k}' must be a table [{k}]")
    scene = {"description": root.get("description", ""), "model": dict(root.get("model", {}))}
    for name, fields in TABLES.items():
        scene[name] = _read_table(name, root.get(name, {}), fields, path)
    return scene
