"""A claim of MODEL.md §8: the paper's words, the numbers, the criterion and the verdict."""
from verification.reports.reproduction.markdown import table


class Claim:
    """One claim: the paper's words, the project's numbers (markdown), criterion, verdict."""

    def __init__(self, key, title, paper):
        self.key = key
        self.title = title
        self.paper = paper
        self.body = []
        self.checks = []  # (text, bool or None for "cannot be evaluated")
        self.criterion = ""
        self.rule = ""
        self.verdict = "not evaluated"
        self.reason = ""
        self.key_numbers = ""
        self.short = ""  # one key number for the readings matrix (empty: the sub-criteria count)

    def check(self, text, value):
        self.checks.append((text, value))
        return value

    def decide(self, rule="all"):
        """rule 'all': agree if every check holds, disagree if none holds, partly otherwise.
        A check that cannot be evaluated (None: a case not produced) caps the verdict at partly."""
        vals = [v for _, v in self.checks]
        held = [v for v in vals if v is True]
        missing = [v for v in vals if v is None]
        if not vals:
            self.verdict = "not evaluated"
        elif len(held) == len(vals):
            self.verdict = "agree"
        elif not held:
            self.verdict = "disagree"
        else:
            self.verdict = "partly"
        if missing and self.verdict == "agree":
            self.verdict = "partly"
        failed = [t for t, v in self.checks if v is False]
        unknown = [t for t, v in self.checks if v is None]
        parts = []
        if failed:
            parts.append("fails: " + "; ".join(failed))
        if unknown:
            parts.append("cannot be evaluated: " + "; ".join(unknown))
        if not parts:
            parts.append("every sub-criterion holds")
        self.reason = ". ".join(parts)

    def markdown(self):
        out = ["## %s" % self.title, "", "**Paper.** " + self.paper, ""]
        out += self.body
        out += ["", "**Criterion.** " + self.criterion, ""]
        if self.checks:
            out.append(table(["sub-criterion", "holds"],
                             [(t, "yes" if v is True else ("**no**" if v is False else "cannot be evaluated"))
                              for t, v in self.checks]))
            out.append("")
        out += ["**Verdict: %s** — %s." % (self.verdict, self.reason), ""]
        return "\n".join(out)


def failed_claim(claim, err):
    claim.body.append("The outputs needed for this claim could not be read: %s." % err)
    claim.criterion = "(not evaluated)"
    claim.verdict = "not evaluated"
    claim.reason = err
    claim.key_numbers = "—"
    return claim
