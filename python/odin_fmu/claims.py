"""The paper's claims (doi 10.3390/jmse11112119, Sections 4.2 and 5) checked against our runs.

    from odin_fmu import claims
    cs = claims.evaluate(rows)             # rows: one dict per run, as tables.aggregate takes
    print(claims.markdown(cs))
    claims.ordering_holds(cs)              # every ordering claim holds, in every case run

Every row has the paper's figure (computed from its Tables 1 and 2 where the text prints a
derived percentage; the text's own figure beside it), ours over the seeds with the 95 %
confidence interval, and a verdict. Nothing here is typed in: the paper's figures come from
`odin_fmu.paper`, ours from the run rows.

Ours: per seed, the same quantity as the paper's (e.g. the SCIS reduction
100 (1 - proposed/R28) of that seed, both runs with the same noise and current), then the
mean over the seeds and the half width of the two-sided 95 % interval of the mean (Student t,
n - 1 degrees of freedom: `metrics.mean_ci`).

Verdicts:
- a direction claim (a reduction or a change whose sign the paper states): `holds` if the
  whole interval lies on the paper's side of 0, `fails` if it lies wholly on the other side,
  `open` if it holds 0 (the seeds do not decide). With one seed the mean alone decides.
- the conclusion's averages: `holds` if ours has the paper's sign and lies within 10
  percentage points of the conclusion's figure, `fails` otherwise.
- the funnel: `holds` if every seed completed and kept the measured error inside rho after 1 s.
- the error does not converge to zero: `holds` if the lower end of the interval of the mean
  |e| (true pose, x, y, z, last 40 s) lies above a tenth of the allowed band theta_t rho(T).
- larger improvement on T1-T4: the reduction of the summed SCIS of T1-T4 minus that of
  T5-T8, in percentage points, judged as a direction claim.
`paper:` rows say where the paper disagrees with itself (a text figure that its tables do not
give, by more than 0.005 percentage points; Table 2's T7 entry for [31]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import metrics, paper

OTHERS = {2: "R28", 3: "R31"}
WHERE = {1: "Section 4.2 (1)", 2: "Section 4.2 (2)"}
BAND = {1: 0.2 * 0.5, 2: 0.1 * 0.2}
"""The allowed error band theta_t rho(T) of each case (Section 4.2: theta_t 0.2 and 0.1,
rho(T) 0.5 and 0.2)."""
CONCLUSION_TOLERANCE = 10.0
"""Percentage points within which our average must lie of the conclusion's."""
MISMATCH = 0.005
"""A text figure more than this (percentage points) from the one its table gives is flagged."""
MISMATCH_AVERAGE = 0.05
"""The same for the conclusion's averages, which the text forms from its rounded figures (84.77
and 84.25 give 84.51, printed 84.50): only a difference beyond rounding is flagged."""
NOT_ZERO_SHARE = 0.1
"""'Does not converge to zero': the final mean |e| above this share of the allowed band."""


@dataclass
class Claim:
    """One row of the claims table. `ours` is (mean, half width of the 95 % interval, n)."""

    group: str
    label: str
    where: str
    paper: float | None
    ours: tuple = (math.nan, math.nan, 0)
    verdict: str = "not run"
    text: float | None = None
    unit: str = "%"
    criterion: str = ""
    key: tuple = field(default=())

    @property
    def holds(self) -> bool:
        return self.verdict == "holds"


def _by(rows) -> dict:
    """(case, method) -> {seed: row} of the completed runs; failed runs under method key -1."""
    out: dict = {}
    for r in rows:
        if r.get("error"):
            out.setdefault(("failed", r["case"], r["method"]), []).append(r["seed"])
            continue
        out.setdefault((r["case"], r["method"]), {})[r["seed"]] = r
    return out


def _per_seed(by, case, other, fn) -> dict:
    """seed -> fn(proposed run, other run) over the seeds both completed."""
    a, b = by.get((case, 1), {}), by.get((case, other), {})
    return {s: fn(a[s], b[s]) for s in sorted(set(a) & set(b))}


def _paired(by, case, other, fn) -> list[float]:
    return list(_per_seed(by, case, other, fn).values())


def _stat(values) -> tuple:
    mean, half = metrics.mean_ci(values)
    return mean, half, len([v for v in values if np.isfinite(v)])


def _direction(ours: tuple, sign: float) -> str:
    mean, half, n = ours
    if n == 0 or not np.isfinite(mean):
        return "not run"
    half = half if np.isfinite(half) else 0.0
    lo, hi = mean - half, mean + half
    if sign >= 0:
        return "holds" if lo > 0 else ("fails" if hi < 0 else "open")
    return "holds" if hi < 0 else ("fails" if lo > 0 else "open")


def _pct(metric):
    def fn(a, b):
        f = paper.change if metric == "sscs" else paper.reduction
        return f(a[metric], b[metric])

    return fn


def _group_gap(a, b) -> float:
    """Reduction of the summed SCIS of T1-T4 minus that of T5-T8 (percentage points)."""
    h = paper.reduction(sum(a[f"scis_T{i}"] for i in range(1, 5)), sum(b[f"scis_T{i}"] for i in range(1, 5)))
    v = paper.reduction(sum(a[f"scis_T{i}"] for i in range(5, 9)), sum(b[f"scis_T{i}"] for i in range(5, 9)))
    return h - v


def _paper_group_gap(case, other) -> float:
    p, q = paper.row(case, 1), paper.row(case, other)
    return paper.reduction(sum(p.scis[:4]), sum(q.scis[:4])) - paper.reduction(
        sum(p.scis[4:]), sum(q.scis[4:])
    )


def evaluate(rows, cases=(1, 2)) -> list[Claim]:
    """Every claim of Sections 4.2 and 5 against the run rows (case, method, seed, error and
    the metrics of `metrics.summarize`). Methods 1, 2 and 3 are needed for the comparisons;
    a claim whose runs are missing is `not run`."""
    by = _by(rows)
    out: list[Claim] = []
    metric_names = [f"scis_T{i}" for i in range(1, 9)] + ["scis_total", "sscs"]
    for case in cases:
        for other, name in OTHERS.items():
            for metric in metric_names:
                p = paper.derived(case, other, metric)
                ours = _stat(_paired(by, case, other, _pct(metric)))
                what = "SSCS change" if metric == "sscs" else "SCIS reduction"
                label = "total" if metric == "scis_total" else ("" if metric == "sscs" else metric[5:])
                out.append(
                    Claim(
                        f"Case {case}: {what} vs {name}",
                        label,
                        WHERE[case],
                        p,
                        ours,
                        _direction(ours, p),
                        paper.text_figure(case, other, metric),
                        criterion="interval on the paper's side of 0",
                        key=("pct", case, other, metric),
                    )
                )
    # Section 5: the averages over the two cases
    if set(cases) >= {1, 2}:
        for (metric, other), text in paper.CONCLUSION.items():
            p = (paper.derived(1, other, metric) + paper.derived(2, other, metric)) / 2
            per_case = [_per_seed(by, c, other, _pct(metric)) for c in (1, 2)]
            common = sorted(set(per_case[0]) & set(per_case[1]))
            ours = _stat([(per_case[0][s] + per_case[1][s]) / 2 for s in common])
            mean = ours[0]
            if ours[2] == 0:
                verdict = "not run"
            else:
                same = np.sign(mean) == np.sign(text)
                verdict = "holds" if same and abs(mean - text) <= CONCLUSION_TOLERANCE else "fails"
            what = "SSCS change" if metric == "sscs" else "SCIS reduction"
            out.append(
                Claim(
                    "Section 5: average of the two cases",
                    f"{what} vs {OTHERS[other]}",
                    "Section 5",
                    p,
                    ours,
                    verdict,
                    text,
                    criterion=f"same sign, within {CONCLUSION_TOLERANCE:g} pp of the text",
                    key=("average", other, metric),
                )
            )
    # qualitative claims
    for case in cases:
        for m in (1, 2, 3):
            done = by.get((case, m), {})
            failed = by.get(("failed", case, m), [])
            n = len(done) + len(failed)
            held = sum(1 for r in done.values() if r["funnel_margin"] < 1.0)
            worst = max((r["funnel_margin"] for r in done.values()), default=math.nan)
            verdict = "not run" if n == 0 else ("holds" if held == n else "fails")
            out.append(
                Claim(
                    f"Case {case}: the funnel holds",
                    OTHERS.get(m, "proposed"),
                    WHERE[case],
                    None,
                    (float(held), math.nan, n),
                    verdict,
                    unit="seeds",
                    criterion=f"max |e|/rho < 1 after 1 s on every seed (worst {worst:.3f})",
                    key=("funnel", case, m),
                )
            )
        done = by.get((case, 1), {})
        vals = [
            float(np.mean([r[f"mean_abs_e_true_{a}"] for a in ("x", "y", "z")]))
            for r in done.values()
            if "mean_abs_e_true_x" in r
        ]
        ours = _stat(vals)
        floor = NOT_ZERO_SHARE * BAND[case]
        if ours[2] == 0:
            verdict = "not run"
        else:
            lo = ours[0] - (ours[1] if np.isfinite(ours[1]) else 0.0)
            verdict = "holds" if lo > floor else "fails"
        out.append(
            Claim(
                f"Case {case}: the error does not converge to zero",
                "proposed, x y z",
                WHERE[case],
                None,
                ours,
                verdict,
                unit="m",
                criterion=f"mean |e| (true, last 40 s) above {floor:g} m "
                f"(a tenth of theta_t rho(T) = {BAND[case]:g} m)",
                key=("not_zero", case),
            )
        )
        for other, name in OTHERS.items():
            p = _paper_group_gap(case, other)
            ours = _stat(_paired(by, case, other, _group_gap))
            stated = "" if case == 1 else " (stated for Case 1 only)"
            out.append(
                Claim(
                    f"Case {case}: larger SCIS reduction on T1-T4 than T5-T8{stated}",
                    f"vs {name}",
                    WHERE[1],
                    p,
                    ours,
                    _direction(ours, 1.0),
                    unit="pp",
                    criterion="reduction of sum T1-T4 minus that of sum T5-T8 > 0",
                    key=("horizontal", case, other),
                )
            )
    return out


def inconsistencies() -> list[str]:
    """Where the paper disagrees with itself, computed from `odin_fmu.paper`."""
    out = []
    for case in (1, 2):
        for other, name in OTHERS.items():
            for metric in [f"scis_T{i}" for i in range(1, 9)] + ["scis_total", "sscs"]:
                t, d = paper.text_figure(case, other, metric), paper.derived(case, other, metric)
                if abs(t - d) > MISMATCH:
                    out.append(
                        f"{WHERE[case]}, against [{'28' if other == 2 else '31'}], "
                        f"{metric.replace('scis_', 'SCIS ')}: the text gives {t:.2f} %, "
                        f"Table {case} gives {d:.2f} %."
                    )
    for (case, other), extra in paper.TEXT_EXTRA.items():
        out.append(
            f"{WHERE[case]}, against [{'28' if other == 2 else '31'}]: the text lists nine "
            f"per-thruster figures for eight thrusters; the ninth, {extra:.2f} %, equals "
            f"the SSCS change ({paper.derived(case, other, 'sscs'):.2f} %)."
        )
    for (metric, other), text in paper.CONCLUSION.items():
        d = (paper.derived(1, other, metric) + paper.derived(2, other, metric)) / 2
        if abs(d - text) > MISMATCH_AVERAGE:
            out.append(
                f"Section 5, {'SSCS' if metric == 'sscs' else 'SCIS'} against "
                f"[{'28' if other == 2 else '31'}]: the conclusion gives {text:.2f} %, "
                f"the mean of Tables 1 and 2 is {d:.2f} %."
            )
    out.append(
        f"Section 5 names [28] for both SCIS averages; {paper.CONCLUSION[('scis_total', 3)]:.2f} % "
        f"is the mean of the reductions against [31] "
        f"({(paper.derived(1, 3, 'scis_total') + paper.derived(2, 3, 'scis_total')) / 2:.2f} %)."
    )
    for c in paper.CORRECTIONS:
        out.append(
            f"Table {c['table']}, {c['row']} {c['column']}: printed {c['printed']:,}; the row "
            f"total {paper.row(c['case'], c['method']).scis_total:,} gives {c['used']:,}, and "
            f"so does the text's {paper.text_figure(2, 3, 'scis_T7'):.2f} % (with {c['printed']:,} "
            f"it would be {paper.printed_t7_reduction():.2f} %). Used: {c['used']:,}."
        )
    return out


def ordering_holds(claims: list[Claim]) -> bool:
    """The ordering claims, in every case run: the proposed method's total SCIS lower than
    R28's and R31's, its SSCS lower than R28's; and the funnel kept by every method."""
    keys = [
        c
        for c in claims
        if c.key[:1] == ("pct",) and (c.key[3] == "scis_total" or (c.key[3] == "sscs" and c.key[2] == 2))
    ]
    keys += [c for c in claims if c.key[:1] == ("funnel",)]
    run = [c for c in keys if c.verdict != "not run"]
    return bool(run) and all(c.holds for c in run)


def _num(x, digits=2):
    return "–" if x is None or not np.isfinite(x) else f"{x:,.{digits}f}"


def _ours(c: Claim) -> str:
    mean, half, n = c.ours
    if n == 0:
        return "–"
    if c.unit == "seeds":
        return f"{mean:.0f} of {n}"
    d = 4 if c.unit == "m" else 2
    return f"{_num(mean, d)} ± {_num(half, d)} (n={n})" if np.isfinite(half) else f"{_num(mean, d)} (n={n})"


def _cell(text: str) -> str:
    """Text for a Markdown table cell: a literal | escaped (|e| in a criterion)."""
    return text.replace("|", "\\|")


def markdown(claims: list[Claim], title="The paper's claims against ours") -> str:
    """The claims table (Markdown), then the paper's inconsistencies."""
    n_hold = sum(c.holds for c in claims)
    n_run = sum(c.verdict != "not run" for c in claims)
    L = [
        f"## {title}",
        "",
        "Paper: the figure computed from its Tables 1 and 2 (Table 2's T7 of [31] as 3,848); text: "
        "the figure the text prints, where it prints one. Ours: per seed the same quantity, then "
        "mean ± half width of the 95 % interval of the mean (Student t). SCIS: the proposed "
        "method's reduction, 100 (1 - proposed/other) %; SSCS: its change, "
        "100 (proposed/other - 1) %; pp: percentage points. A direction claim holds when the "
        "whole interval lies on the paper's side of 0, fails when it lies on the other side, and "
        "is open when it holds 0.",
        "",
        f"{n_hold} of {n_run} claims hold; ordering claims (total SCIS below R28 and R31, SSCS "
        f"below R28, funnel kept): {'all hold' if ordering_holds(claims) else 'not all hold'}.",
        "",
        "| claim | | where | paper (tables) | text | ours | verdict | criterion |",
        "|---|---|---|---:|---:|---:|---|---|",
    ]
    for c in claims:
        unit = "" if c.unit in ("seeds", "m") else f" {c.unit}"
        paper_cell = "–" if c.paper is None else f"{_num(c.paper)}{unit}"
        text_cell = "–" if c.text is None else f"{_num(c.text)}{unit}"
        ours_cell = _ours(c) + ("" if c.ours[2] == 0 or c.unit in ("seeds", "m") else unit)
        L.append(
            f"| {_cell(c.group)} | {_cell(c.label)} | {c.where} | {paper_cell} | {text_cell} | "
            f"{ours_cell} | **{c.verdict}** | {_cell(c.criterion)} |"
        )
    L += ["", "### Where the paper disagrees with itself", ""]
    L += [f"- {s}" for s in inconsistencies()]
    return "\n".join(L) + "\n"


def summary_lines(claims: list[Claim]) -> list[str]:
    """A few lines for a terminal: the count and the claims that do not hold."""
    bad = [c for c in claims if c.verdict in ("fails", "open")]
    head = (
        f"claims: {sum(c.holds for c in claims)} of {sum(c.verdict != 'not run' for c in claims)} "
        f"hold; ordering claims {'all hold' if ordering_holds(claims) else 'NOT all hold'}"
    )
    return [head] + [
        f"  {c.verdict}: {c.group} {c.label} (paper {_num(c.paper)}, ours {_ours(c)})" for c in bad
    ]


def rows(claims: list[Claim]) -> list[dict]:
    """One CSV row per claim."""
    return [
        dict(
            group=c.group,
            label=c.label,
            where=c.where,
            unit=c.unit,
            paper="" if c.paper is None else c.paper,
            text="" if c.text is None else c.text,
            mean=c.ours[0],
            ci95=c.ours[1],
            n=c.ours[2],
            verdict=c.verdict,
            criterion=c.criterion,
        )
        for c in claims
    ]


def write(out, run_rows, cases=(1, 2), echo=True) -> str:
    """Evaluate the claims on `run_rows`, write `claims.md` and `claims.csv` into `out`, print
    the table (`echo`) and return its Markdown (for tables.md)."""
    from pathlib import Path

    from .tables import write_csv

    out = Path(out)
    cs = evaluate(run_rows, tuple(cases))
    md = markdown(cs)
    n = len({r["seed"] for r in run_rows})
    (out / "claims.md").write_text(f"# The paper's claims, {n} seeds\n\n" + md.split("\n", 2)[2])
    write_csv(
        out / "claims.csv",
        rows(cs),
        ("group", "label", "where", "unit", "paper", "text", "mean", "ci95", "n", "verdict", "criterion"),
    )
    if echo:
        print(md)
        print("\n".join(summary_lines(cs)))
    return md
