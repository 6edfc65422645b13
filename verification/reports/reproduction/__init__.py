"""REPRODUCTION.md: the claims of MODEL.md section 8 on the outputs of scripts/reproduce.sh, one
module per figure's claim (fig2 ... fig9, limit), the reading of the outputs (outputs, numerics),
the verdict (verdicts), the sections around the claims (header, observations, readings_section)
and the main (report)."""
