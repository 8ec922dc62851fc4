"""The workflow's tables as LaTeX tabulars, for the manuscript's ``\\input``.

One function per table, each taking the table the workflow writes as CSV (a DataFrame)
and returning the tabular's text. The numbers themselves come from the package functions
named in each docstring; this module only lays them out.
"""

import numpy as np

from leishsim.video.summary import LITERATURE_WIDTHS


def _tabular(columns, header, body, *, ruled=True):
    r"""``\begin{tabular}{columns}``, the header lines, a rule, the body lines, ``\end``;
    with ``ruled``, rules above the header and below the body as well."""
    rule = [r"\hline"] if ruled else []
    return "\n".join([rf"\begin{{tabular}}{{{columns}}}", *rule, *header, r"\hline", *body, *rule,
                      r"\end{tabular}"]) + "\n"


def drag_difference_tabular(table, elements="curved"):
    """Table 1 (:func:`leishsim.analysis.drag.drag_difference_table`) at one element
    geometry: rows h; columns θ/π, then body length; "·" where the cell reaches the wall.
    Values in percent to one decimal."""
    table = table[table["elements"] == elements]
    angles = table[table["part"] == "angle"].pivot(index="h", columns="theta_over_pi", values="drag_difference")
    lengths = table[table["part"] == "body length"].pivot(index="h", columns="body_length",
                                                          values="drag_difference")

    def cell(value):
        return r"$\cdot$" if np.isnan(value) else f"{value:.1f}"

    header = [rf" & \multicolumn{{{angles.shape[1]}}}{{c|}}{{$\theta/\pi$}}"
              rf" & \multicolumn{{{lengths.shape[1]}}}{{c}}{{body length}} \\",
              "$h$ & " + " & ".join(f"{v:g}" for v in angles.columns) + " & "
              + " & ".join(f"{v:g}" for v in lengths.columns) + r" \\"]
    body = [f"{h:g} & " + " & ".join(cell(v) for v in angles.loc[h]) + " & "
            + " & ".join(cell(v) for v in lengths.loc[h]) + r" \\" for h in angles.index]
    return _tabular("c|" + "c" * angles.shape[1] + "|" + "c" * lengths.shape[1], header, body, ruled=False)


def long_time_tabular(table):
    """The long-time runs (rows of :func:`leishsim.analysis.long_time.run_summary`, with
    their run specs): start (θ/π, h, ψ/π) and beat phase, wall-force strength g ("—":
    none), beats, outcome, the end (θ̄/π, h̄, ψ̄/π) and, for contact, the part touched and
    its distance from the flagellar tip."""

    def contact(row):
        if row["outcome"] != "contact":
            return ""
        if row["contact_part"] == "flagellum":
            return f"flagellum, {row['contact_distance_from_tip']:.3f} from tip"
        return str(row["contact_part"])

    header = [r"run & start $(\theta/\pi, h, \psi/\pi)$ & phase & $g$ & beats & outcome & "
              r"end $(\bar\theta/\pi, \bar h, \bar\psi/\pi)$ & first contact \\"]
    body = []
    for row in table.to_dict("records"):
        force = f"{row['wall_force']:.0e}".replace("e+0", "e") if row["wall_force"] > 0 else "—"
        name = str(row["run"]).replace("_", r"\_")
        body.append(f"{name} & ({row['theta_over_pi']:.3g}, {row['h']:.3g}, {row['roll_over_pi']:.3g}) & "
                    f"{row['start_phase']:.3g} & {force} & {row['beats']:g} & {row['outcome']} & "
                    f"({row['final_theta_over_pi']:.3f}, {row['final_h']:.3f}, {row['final_roll_over_pi']:.3f}) & "
                    f"{contact(row)} \\\\")
    return _tabular("llllllll", header, body)


def beat_parameters_tabular(summary):
    """The Fig. 4a table (:func:`leishsim.video.summary.population_summary`): feature,
    mean ± SD (3 significant figures), then the widths the study takes from the literature."""
    body = []
    for row in summary.itertuples():
        unit = r"\si{\hertz}" if row.unit == "Hz" else r"\si{\um}"
        body.append(f"{row.feature} & ${row.mean:.3g} \\pm {row.sd:.3g}$ {unit}\\\\")
    for label, value, _ in LITERATURE_WIDTHS:
        body.append(f"{label} & {value:g} \\si{{\\um}} (Wheeler et al.\\ 2011)\\\\")
    return _tabular("ll", [r"Feature & Mean ($\pm$ S.D.)\\"], body)


#: Characters of the tables' plain text and their LaTeX (the barred letters first: a combining macron)
_LATEX_TEXT = (("ψ̄", r"$\bar\psi$"), ("θ̄", r"$\bar\theta$"), ("h̄", r"$\bar h$"), ("ψ", r"$\psi$"),
               ("θ", r"$\theta$"), ("π", r"$\pi$"), ("→", r"$\to$"), ("±", r"$\pm$"), ("%", r"\%"), ("_", r"\_"),
               ("&", r"\&"))


def latex_text(text):
    """Plain table text (names with underscores, Greek letters, h̄) as LaTeX."""
    for plain, latex in _LATEX_TEXT:
        text = text.replace(plain, latex)
    return text


def findings_tabular(table):
    """The findings against the study (:func:`leishsim.analysis.findings.findings_table`):
    finding, the study's claim, our result, the checks run, the verdict; text columns wrapped."""
    header = [r"& the study's claim & our result & checks & verdict \\"]
    body = [" & ".join([row["finding"], *(latex_text(str(row[key])) for key in ("claim", "result", "checks")),
                        rf"\textbf{{{latex_text(row['verdict'])}}}"]) + r" \\" for row in table.to_dict("records")]
    return _tabular(r"l p{0.19\textwidth} p{0.35\textwidth} p{0.19\textwidth} p{0.1\textwidth}", header, body)
