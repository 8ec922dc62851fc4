"""The study's six findings against ours: claim, our result, the checks run and a verdict.

Walker et al. (2019). Each finding is read from the workflow's tables by a rule of its
own (below), so the verdict follows the numbers wherever they move:

- F1 (Fig. 6, §3.3): the puller has no stable boundary swimming without a force. Reproduced
  when no fixed point of a puller plane is stable.
- F2 (Fig. 7, §3.4-3.5): the pusher swims stably at a constant separation. Over the pusher
  runs of the default body that outlast the study's window
  (:data:`leishsim.analysis.long_time.STUDY_WINDOW`): reproduced when every one ends
  "stable near wall"; reproduced only over the study's window when h̄ of every one is
  steady over the window (``window_steady_height``: the claim is a constant separation)
  but not all end settled; not reproduced otherwise.
- F3 (§3.2): the beat plane aligns "normal to the boundary", more so for the large body.
  Reading (a): the beat plane comes to contain the wall normal, the roll ψ falls toward 0;
  reading (b): the beat plane's own normal comes to lie along the wall normal, ψ grows
  toward π/2. From the roll drift of the runs whose roll rates the workflow maps (config
  ``long_time.alignment_rates.runs``: tip first with the force, the default body and 1/100
  of its volume): reproduced when ψ falls and falls more for the default body;
  depends on the reading when ψ grows (reading (b)'s direction); not reproduced otherwise.
- F4 (Table 1, §3.3): the drag difference across the cell grows toward the wall and with
  the body. Reproduced when it does at every point of our table where both neighbours have a
  value; the count within the printed precision is reported beside it.
- F5 (§3.5): with the repulsive force every surface-bound puller is deflected. Reproduced
  when no puller run with the force touches the wall or settles near it and one or more
  are deflected.
- F6 (Appendix C): body morphology changes the behaviours only in degree. Reproduced when the
  smallest and the largest value of every sweep end with the same outcome, having turned
  (θ̄) and moved (h̄) in the same directions.

Where the runs are too short to decide (the quick configuration), the verdict is
"undecided" and says why.
"""

import numpy as np
import pandas as pd

from leishsim.analysis.long_time import STUDY_WINDOW

VERDICTS = ("reproduced", "not reproduced", "reproduced only over the study's window", "depends on the reading",
            "undecided")
FINDING_COLUMNS = ("finding", "claim", "result", "checks", "verdict")


def _g(value):
    return f"{value:.3g}"


def _runs(long_time, *, mode, force=None, reduced=False, sweeps=False):
    """Rows of the run table of one mode, with the force (True), without it (False) or
    either (None), of the default body or the body of reduced volume, sweep members or not."""
    runs = long_time[long_time["mode"] == mode]
    runs = runs[runs["run"].astype(str).str.contains("/") == sweeps]
    if force is not None:
        runs = runs[(runs["wall_force"] > 0) == force]
    volume = runs["body_volume_factor"] if "body_volume_factor" in runs else pd.Series(np.nan, index=runs.index)
    return runs[(volume.fillna(1.0) < 1.0) == reduced]


def puller_without_force(planes):
    """F1 from the phase-plane summary (rows of ``plane``)."""
    pullers = planes[planes["mode"] == "puller"]
    stable = pullers["fixed_point_kinds"].str.contains(r"\bstable", regex=True)
    counts = ", ".join(f"{row.plane} {row.fixed_points}" for row in pullers.itertuples())
    repelling = ", ".join(row.plane for row in pullers.itertuples() if row.theta_nullcline_repelling) or "none"
    return {"claim": "without a force the puller has no stable boundary swimming (Fig. 6)",
            "result": f"fixed points per puller plane: {counts}; θ-nullcline repelling in: {repelling}",
            "checks": "default body and 1/100 of its volume, a zoomed plane near the wall, the averaging error "
                      "of every point",
            "verdict": "not reproduced" if stable.any() else "reproduced"}


def pusher_near_wall(long_time):
    """F2 from the run table (:func:`leishsim.analysis.long_time.run_summary` rows)."""
    claim = "the pusher swims stably at a constant separation from the wall (Fig. 7, §3.4-3.5)"
    checks = ("with and without the force, weak and strong force, two start phases, half the step, "
              "the mesh near contact, the body of 1/100 the volume")
    runs = _runs(long_time, mode="pusher")
    runs = runs[runs["beats"] >= STUDY_WINDOW[1] + 1.0]
    if runs.empty:
        return {"claim": claim, "result": "no pusher run outlasts the study's window", "checks": checks,
                "verdict": "undecided"}
    steady = runs["window_steady_height"].astype(bool)
    settled_at_window_end = runs["outcome_at_window_end"] == "stable near wall"
    settled = runs["outcome"] == "stable near wall"
    reduced = _runs(long_time, mode="pusher", reduced=True)
    result = (f"{len(runs)} runs of {_g(runs['beats'].min())}-{_g(runs['beats'].max())} beats; over beats "
              f"{_g(STUDY_WINDOW[0])}-{_g(STUDY_WINDOW[1])} h̄ spans {_g(runs['window_h_range'].min())}-"
              f"{_g(runs['window_h_range'].max())}, steady in {int(steady.sum())} of {len(runs)}, and "
              f"{int(settled_at_window_end.sum())} would count as stable (θ̄ settled too) at beat "
              f"{_g(STUDY_WINDOW[1])}; at the end "
              + ", ".join(f"{count} {outcome}" for outcome, count in runs["outcome"].value_counts().items()))
    leaving = runs["leaving_beat"].dropna()
    if len(leaving):
        result += f", leaving visibly at beat {_g(leaving.min())}-{_g(leaving.max())}"
    if len(reduced):
        result += "; body volume/100: " + ", ".join(f"{row.run} {row.outcome}" for row in reduced.itertuples())
    if settled.all():
        verdict = "reproduced"
    elif steady.all():
        verdict = "reproduced only over the study's window"
    else:
        verdict = "not reproduced"
    return {"claim": claim, "result": result, "checks": checks, "verdict": verdict}


def _roll_drift(row):
    return float(row["final_roll_over_pi"] - row["initial_roll_over_pi"])


def beat_plane_alignment(long_time, step_check, alignment_runs):
    """F3 from the run table and the step checks: the roll drift of ``alignment_runs`` (the
    runs whose beat-averaged roll rates the workflow maps, config
    ``long_time.alignment_rates.runs``: the default body's and the reduced body's).
    Reproduced when the roll falls toward 0, reading (a), and faster (per beat) for the
    default body; depends on the reading when it grows toward π/2, reading (b)."""
    claim = "the beat plane aligns normal to the boundary, more so for the large body (§3.2)"
    runs = long_time[long_time["run"].isin(alignment_runs)]
    volume = runs["body_volume_factor"] if "body_volume_factor" in runs else pd.Series(np.nan, index=runs.index)
    default, small = runs[volume.fillna(1.0) == 1.0], runs[volume.fillna(1.0) < 1.0]
    checks = "two starts, two start rolls, two bodies, with and without the force; the step halved and quartered"
    if default.empty or small.empty:
        return {"claim": claim, "result": "the alignment runs lack the default or the reduced body", "checks": checks,
                "verdict": "undecided"}
    (large, large_beats), (little, little_beats) = ((_roll_drift(rows.iloc[0]), rows.iloc[0]["beats"])
                                                    for rows in (default, small))
    result = (f"ψ̄/π drifts from {_g(default.iloc[0]['roll_over_pi'])} by {_g(large)} in {_g(large_beats)} beats "
              f"(default body) and by {_g(little)} in {_g(little_beats)} beats (volume/100)")
    checked = step_check[step_check["production"] == default.iloc[0]["run"]]
    if len(checked) and np.isfinite(checked["extrapolated_roll_drift_over_pi"].iloc[0]):
        row = checked.iloc[0]
        result += (f"; extrapolated in the step, {_g(row['extrapolated_roll_drift_over_pi'])} over "
                   f"{_g(row['drift_beats'])} beats (observed order {_g(row['observed_order_roll'])})")
    larger_for_large_body = abs(large) / large_beats > abs(little) / little_beats  # per beat
    result += (f"; reading (a), ψ → 0: {'yes' if large < 0 else 'no'}; reading (b), ψ → π/2: "
               f"{'yes' if large > 0 else 'no'}; larger for the large body: {'yes' if larger_for_large_body else 'no'}")
    if large < 0 and larger_for_large_body:
        verdict = "reproduced"
    elif large > 0:
        verdict = "depends on the reading"
    else:
        verdict = "not reproduced"
    return {"claim": claim, "result": result, "checks": checks, "verdict": verdict}


def drag_difference(drag, comparison):
    """F4 from our Table 1 with the published values and its comparison (curved elements)."""
    table = drag[drag["elements"] == "curved"]
    decreasing_in_h, increasing_in_body = [], []
    for _, column in table[table["part"] == "angle"].groupby("theta_over_pi"):
        values = column.sort_values("h")["drag_difference"].dropna().to_numpy()
        decreasing_in_h.append(bool(np.all(np.diff(values) < 0)))
    for _, row in table[table["part"] == "body length"].groupby("h"):
        values = row.sort_values("body_length")["drag_difference"].dropna().to_numpy()
        increasing_in_body.append(bool(np.all(np.diff(values) > 0)))
    curved = comparison[comparison["elements"] == "curved"]
    cells, within = int(curved["cells"].sum()), int(curved["within_rounding"].sum())
    result = (f"falls with h at {sum(decreasing_in_h)} of {len(decreasing_in_h)} angles and grows with the body "
              f"at {sum(increasing_in_body)} of {len(increasing_in_body)} heights; {within} of {cells} cells "
              f"within the printed precision (± 0.05), the others up to "
              f"{_g(curved['max_beyond_rounding_percent'].max())} % beyond it")
    trends = all(decreasing_in_h) and all(increasing_in_body)
    return {"claim": "the drag difference across the cell grows toward the wall and with the body (Table 1)",
            "result": result, "checks": "curved and flat elements, the original's mesh, the published rounding",
            "verdict": "reproduced" if trends else "not reproduced"}


def pullers_with_force(long_time):
    """F5 from the run table: every puller run and sweep member with the force."""
    runs = pd.concat([_runs(long_time, mode="puller", force=True, reduced=reduced, sweeps=sweeps)
                      for reduced in (False, True) for sweeps in (False, True)])
    counts = runs["outcome"].value_counts()
    result = f"{len(runs)} runs with the force: " + ", ".join(f"{count} {outcome}" for outcome, count in counts.items())
    held = counts.get("contact", 0) + counts.get("stable near wall", 0)
    verdict = "not reproduced" if held else ("reproduced" if counts.get("deflected", 0) else "undecided")
    return {"claim": "with the repulsive force every surface-bound puller is deflected (§3.5)", "result": result,
            "checks": "force strengths 1e3-3e4, body lengths, aspect ratios, tip-first and parallel starts",
            "verdict": verdict}


def morphology(sweep_ends):
    """F6 from the smallest and largest value of each sweep: the same outcome, and θ̄ and h̄
    changed in the same direction (the turn and the rise of the same sign) at both ends."""
    rows = sweep_ends.set_index(["sweep", "end"])
    same, parts = [], []
    for sweep in sweep_ends["sweep"].unique():
        small, large = rows.loc[(sweep, "smallest")], rows.loc[(sweep, "largest")]
        same.append(small["outcome"] == large["outcome"] and np.sign(small["turn_over_pi"]) == np.sign(
            large["turn_over_pi"]) and np.sign(small["rise"]) == np.sign(large["rise"]))
        parts.append(f"{sweep}: {small['outcome']}, turn {_g(small['turn_over_pi'])}π, rise {_g(small['rise'])} / "
                     f"{large['outcome']}, {_g(large['turn_over_pi'])}π, {_g(large['rise'])}")
    return {"claim": "body morphology changes the behaviours only in degree (Appendix C)",
            "result": "smallest / largest value: " + "; ".join(parts),
            "checks": "body length (with and without the force), aspect ratio, force strength",
            "verdict": "reproduced" if all(same) else "not reproduced"}


def findings_table(*, phase_planes, long_time, step_check, drag, drag_comparison, sweep_ends, alignment_runs):
    """One row per finding F1-F6 (:data:`FINDING_COLUMNS`), from the workflow's tables and
    the names of the alignment runs (:func:`beat_plane_alignment`)."""
    rows = [puller_without_force(phase_planes), pusher_near_wall(long_time),
            beat_plane_alignment(long_time, step_check, alignment_runs), drag_difference(drag, drag_comparison),
            pullers_with_force(long_time), morphology(sweep_ends)]
    return pd.DataFrame([{"finding": f"F{k}", **row} for k, row in enumerate(rows, start=1)],
                        columns=list(FINDING_COLUMNS))
