"""`python3 -m verification.reports.reproduction`: writes verification/REPRODUCTION.md (report.py)."""
import sys

from verification.reports.reproduction.report import main

sys.exit(main(sys.argv))
