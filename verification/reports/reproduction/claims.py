"""Every claim in the report's order, and their evaluation on one set of outputs."""
from verification.reports.reproduction.fig2 import claim_fig2
from verification.reports.reproduction.fig3 import claim_fig3
from verification.reports.reproduction.fig4 import claim_fig4
from verification.reports.reproduction.fig5 import claim_fig5
from verification.reports.reproduction.fig6 import claim_fig6
from verification.reports.reproduction.fig7 import claim_fig7
from verification.reports.reproduction.fig8 import claim_fig8
from verification.reports.reproduction.fig9 import claim_fig9
from verification.reports.reproduction.limit import claim_limit
from verification.reports.reproduction.verdicts import Claim, failed_claim


CLAIMS = (claim_fig2, claim_fig3, claim_fig4, claim_fig5, claim_fig6, claim_fig7, claim_fig8, claim_fig9, claim_limit)


def evaluate_claims(ctx):
    """Every claim of MODEL.md §8 on the outputs of ctx, in order; a claim whose outputs cannot be
    read is 'not evaluated' (it must not hide the other claims)."""
    claims = []
    for fn in CLAIMS:
        try:
            claims.append(fn(ctx))
        except Exception as e:  # noqa: BLE001 - one broken output must not hide the other claims
            c = Claim(fn.__name__.replace("claim_", ""), fn.__name__.replace("claim_", "").capitalize(),
                      "(see MODEL.md §8)")
            claims.append(failed_claim(c, "%s: %s" % (type(e).__name__, e)))
    return claims
