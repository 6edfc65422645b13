"""The report generators of verification/ (REPRODUCTION.md, DEM.md, LAYER.md, PERFORMANCE.md,
and FE.md's FEniCSx comparison: fenicsx_report).

Run from the repository root as modules, e.g. `python3 -m verification.reports.reproduction`
(the shell entry points in scripts/ do so); `common` holds what they share.
"""
