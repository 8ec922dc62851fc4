"""Compare the long-time runs of two checkouts' results, run by run.

For a change that moves trajectories (a quadrature, an integrator, a tolerance), the runs
before and after it are set side by side: for every run of ``long_time: runs`` (the second
checkout's config/config.yaml) whose table both hold, its outcome, duration (the contact
time, for a contact) and end state (h̄, θ̄/π, ψ̄/π, running means over the last period:
:func:`leishsim.analysis.long_time.run_summary`) in each, and the largest differences of the
two trajectories' running period means over their common span
(:func:`leishsim.analysis.long_time.running_mean_difference`). Below them, the same
differences for each step check of ``long_time: step_check`` (the production step against
the refined one, second checkout): a change whose differences sit inside those moves the
runs by less than the time step's own error.
Run: python tests/benchmarks/compare_runs.py BEFORE_CHECKOUT AFTER_CHECKOUT
(each with its results/trajectories/, as ``snakemake results/trajectories/<run>.parquet`` leaves them).
"""

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from leishsim.analysis.long_time import run_summary, running_mean_difference
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import run_swimmer
from leishsim.io import read_table, run_table_path

DIFFERENCES = ("max_difference_h", "max_difference_theta_over_pi", "max_difference_roll_over_pi")
END_STATE = ("outcome", "duration", "final_h", "final_theta_over_pi", "final_roll_over_pi")


def run(checkout, name):
    """(trajectory, cell, summary) of one run of a checkout, the cell from the table's own parameters."""
    trajectory, provenance = read_table(Path(checkout) / run_table_path(name))
    parameters = provenance["parameters"]
    cell = run_swimmer(parameters["swimmer"], parameters["beat"], RunSpec.from_config(parameters["run"]))
    return trajectory, cell, run_summary(cell, trajectory)


def differences(ours, theirs, period):
    try:
        result = running_mean_difference(ours, theirs, period)
    except ValueError:  # a run shorter than two periods
        return dict.fromkeys(DIFFERENCES, np.nan)
    return {key: result[key] for key in DIFFERENCES}


def comparison(before, after, names):
    rows = []
    for name in names:
        if not all((Path(checkout) / run_table_path(name)).exists() for checkout in (before, after)):
            continue
        (old, _, old_summary), (new, cell, new_summary) = run(before, name), run(after, name)
        rows.append({"run": name, **{f"{key}_before": old_summary[key] for key in END_STATE},
                     **{f"{key}_after": new_summary[key] for key in END_STATE},
                     **differences(new, old, cell.period)})
    return pd.DataFrame(rows)


def main(before, after):
    config = yaml.safe_load((Path(after) / "config" / "config.yaml").read_text())["long_time"]
    table = comparison(before, after, list(config["runs"]))
    pd.set_option("display.width", 250)
    pd.set_option("display.max_columns", 30)
    print(table.to_string(index=False, float_format=lambda value: f"{value:.4g}"))
    changed = table[table["outcome_before"] != table["outcome_after"]]
    print(f"\n{len(table)} runs; outcome changed in {len(changed)}: {changed['run'].tolist()}")
    print("largest differences of the running means over all runs: "
          + ", ".join(f"{key} {table[key].max():.3g}" for key in DIFFERENCES))
    print("the step checks' own, production step against the refined one:")
    for check in config["step_check"]:
        if not all((Path(after) / run_table_path(check[step])).exists() for step in ("production", "refined")):
            print(f"  {check['production']}: not run")
            continue
        (production, cell, _), (refined, _, _) = run(after, check["production"]), run(after, check["refined"])
        print(f"  {check['production']}: " + ", ".join(
            f"{key} {value:.3g}" for key, value in differences(production, refined, cell.period).items()))


if __name__ == "__main__":
    main(*sys.argv[1:3])
