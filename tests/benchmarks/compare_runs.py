"""Compare the long-time runs and sweep members of two workflow results, run by run.

For a change that moves trajectories (a quadrature, an integrator, a tolerance), the
results before and after it are set side by side: for every run of
``results/tables/long_time.csv`` its outcome, duration (the contact time, for a contact)
and end state (h̄, θ̄/π, ψ̄/π: running means over the last period) in each, and the largest
differences of the two trajectories' running period means over their common span
(:func:`leishsim.analysis.long_time.running_mean_difference`). Beside them, the largest
such differences of the step checks (``long_time_step_check.csv`` of the second results):
a change whose differences sit inside those moves the runs by less than the time step's
own error. Run: python tests/benchmarks/compare_runs.py BEFORE/results AFTER/results
"""

import sys
from pathlib import Path

import numpy as np
import pandas as pd

from leishsim.analysis.long_time import running_mean_difference
from leishsim.io import read_table, run_table_path

DIFFERENCES = ("max_difference_h", "max_difference_theta_over_pi", "max_difference_roll_over_pi")
END_STATE = ("outcome", "duration", "final_h", "final_theta_over_pi", "final_roll_over_pi")


def trajectory(results, run):
    """The run's table and its beat period (from the beat it was run with)."""
    table, provenance = read_table(Path(results).parent / run_table_path(run))
    return table, 1.0 / provenance["parameters"]["beat"]["frequency"]


def comparison(before, after):
    """One row per run: the end state before and after, and the trajectories' largest differences."""
    tables = [pd.read_csv(Path(results) / "tables" / "long_time.csv").set_index("run") for results in (before, after)]
    rows = []
    for run in tables[0].index.intersection(tables[1].index):
        row = {"run": run}
        for label, table in zip(("before", "after"), tables):
            row.update({f"{key}_{label}": table.loc[run, key] for key in END_STATE})
        (ours, period), (theirs, _) = (trajectory(results, run) for results in (after, before))
        try:
            difference = running_mean_difference(ours, theirs, period)
        except ValueError:  # a run shorter than two periods
            difference = dict.fromkeys(DIFFERENCES, np.nan)
        row.update({key: difference[key] for key in DIFFERENCES})
        rows.append(row)
    return pd.DataFrame(rows)


def main(before, after):
    table = comparison(before, after)
    pd.set_option("display.width", 250)
    pd.set_option("display.max_columns", 30)
    pd.set_option("display.max_rows", 200)
    print(table.to_string(index=False, float_format=lambda value: f"{value:.4g}"))
    changed = table[table["outcome_before"] != table["outcome_after"]]
    print(f"\n{len(table)} runs; outcome changed in {len(changed)}: {changed['run'].tolist()}")
    print("largest differences of the running means, all runs: "
          + ", ".join(f"{key} {table[key].max():.3g}" for key in DIFFERENCES))
    step = pd.read_csv(Path(after) / "tables" / "long_time_step_check.csv")
    print("the step checks' own (production against refined step):")
    print(step[["production", *DIFFERENCES]].to_string(index=False, float_format=lambda value: f"{value:.3g}"))


if __name__ == "__main__":
    main(*sys.argv[1:3])
