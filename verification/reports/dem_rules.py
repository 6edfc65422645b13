"""The DEM reports' formulas and comparison rules (DEM.md): the coordination number of the void
ratio and the two agreement rules, shared by dem_report and dem_walled_report."""
import math


def N_of_nu(nu):
    """Coordination number of the void ratio, MODEL.md (3.23)."""
    sq3 = math.sqrt(3.0)
    return (36 - 4 * math.pi * sq3 - math.pi ** 2 * (1 + nu)) / (6 - math.pi * sq3)


def nu_of_N(N):
    """(3.23) inverted: the void ratio whose coordination number is N."""
    sq3 = math.sqrt(3.0)
    return (36 - 4 * math.pi * sq3 - N * (6 - math.pi * sq3)) / math.pi ** 2 - 1


# the comparison rules of DEM.md


def agreement(model, dem, missing="no comparison"):
    """A scalar: the model *agrees* within 20 % of the DEM, else *differs* with the factor;
    missing where either value is not finite or the DEM's is 0."""
    if not (math.isfinite(model) and math.isfinite(dem)) or dem == 0:
        return missing
    r = model / dem
    return "agrees" if abs(r - 1) <= 0.2 else "differs (model/DEM = %.2f)" % r


def direction_agreement(a, b, digits=0):
    """Two directions in degrees (mod 180): agree within 15°."""
    d = abs((a - b + 90) % 180 - 90)
    return ("agrees" if d <= 15 else "differs") + " (%.*f° apart)" % (digits, d)
