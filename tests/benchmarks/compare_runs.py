"""Compare the long-time runs of two workflow runs: the table a change of integrator needs.

For every trajectory both results folders hold (``results/trajectories/*.parquet``), this
prints the outcome and duration of each, its end state (h̄, θ̄/π, ψ̄/π over the last
period, :func:`leishsim.analysis.long_time.run_summary`) and the largest difference of
the running period means over the whole run
(:func:`~leishsim.analysis.long_time.running_mean_difference`). Then, for each step check
of the configuration (``long_time: step_check``), the same largest difference between its
production run and the run at half the step, in each folder: a change's differences are
to be read against these.
Run: python tests/benchmarks/compare_runs.py BEFORE/results AFTER/results [config/config.yaml]
"""

import sys
from pathlib import Path

import pandas as pd
import yaml

from leishsim.analysis.long_time import run_summary, running_mean_difference
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table

KEYS = ("h", "theta_over_pi", "roll_over_pi")


def load(results, name):
    trajectory, provenance = read_table(Path(results) / "trajectories" / f"{name}.parquet")
    return trajectory, swimmer_of(provenance["parameters"])


def comparison(before, after):
    """One row per run in both folders: outcome, duration and end state before and after,
    and the largest differences of the running means."""
    names = sorted({path.stem for path in Path(before, "trajectories").glob("*.parquet")}
                   & {path.stem for path in Path(after, "trajectories").glob("*.parquet")})
    rows = []
    for name in names:
        (old, cell), (new, _) = load(before, name), load(after, name)
        summaries = run_summary(cell, old), run_summary(cell, new)
        row = {"run": name}
        for label, summary in zip(("before", "after"), summaries):
            row[f"outcome_{label}"] = summary["outcome"]
            row[f"duration_{label}"] = summary["duration"]
            for key in KEYS:
                row[f"final_{key}_{label}"] = summary[f"final_{key}"]
        difference = running_mean_difference(new, old, cell.period)
        row.update({f"max_difference_{key}": difference[f"max_difference_{key}"] for key in KEYS})
        rows.append(row)
    return pd.DataFrame(rows)


def step_checks(results, checks):
    """The largest running-mean differences of each step check's two runs in ``results``."""
    rows = []
    for check in checks:
        (production, cell), (refined, _) = load(results, check["production"]), load(results, check["refined"])
        difference = running_mean_difference(production, refined, cell.period)
        rows.append({"production": check["production"], "beats": difference["beats"],
                     **{f"max_difference_{key}": difference[f"max_difference_{key}"] for key in KEYS}})
    return pd.DataFrame(rows)


def main(before, after, config="config/config.yaml"):
    pd.set_option("display.width", 250)
    pd.set_option("display.max_columns", 30)
    print(comparison(before, after).to_string(index=False, float_format="%.4g"))
    checks = yaml.safe_load(Path(config).read_text())["long_time"]["step_check"]
    for label, results in (("before", before), ("after", after)):
        print(f"\nstep checks, {label}:")
        print(step_checks(results, checks).to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main(*sys.argv[1:])
