"""Key numbers of a quick workflow run, and the committed reference copy of them.

The reproducibility test compares a fresh quick run with ``reference_values.json``. After
a change that is meant to move these numbers (and only then), regenerate the file from a
quick run and commit it with the change, saying why the numbers moved:

    snakemake all --cores 2 --configfile config/quick.yaml
    python3 tests/workflow/reference_values.py .        # the run's repository root
"""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

REFERENCE = Path(__file__).with_name("reference_values.json")
PLANES = ("puller", "pusher", "reduced_puller")
BEAT_COLUMNS = ("frequency_hz", "wavelength_um", "amplitude_um", "flagellum_length_um", "body_length_um")


def quick_population(root):
    """The number of synthetic cells the quick configuration tracks (``video.population``)."""
    return yaml.safe_load((Path(root) / "config" / "quick.yaml").read_text())["video"]["population"]


def key_numbers(root):
    """{name: number or text} from the quick run under ``root``, read at full precision from its
    parquet files: the drag table, the phase-plane field at every solved grid point, every
    tracked cell's fitted beat parameters, the end state of every long-time run and sweep
    value (:func:`leishsim.analysis.long_time.run_summary`), and the outcome, time to contact and
    angle at contact of each cell simulated as itself."""
    from leishsim.analysis.long_time import run_summary
    from leishsim.analysis.runs import swimmer_of
    from leishsim.io import read_table, run_table_path

    results = Path(root) / "results"
    numbers = {}
    drag = read_table(results / "drag/drag_difference.parquet")[0].dropna(subset=["drag_difference"])
    for row in drag.itertuples():
        key = f"drag/{row.elements}/{row.part}/{row.h:g}/{row.theta_over_pi:g}/{row.body_length:g}"
        numbers[key] = row.drag_difference
    for plane in PLANES:
        field = read_table(results / f"phase_planes/{plane}.parquet")[0]
        for row in field[~field["masked"]].itertuples():
            key = f"phase_plane/{plane}/{row.h:.6g}/{row.theta / np.pi:.6g}"
            numbers[f"{key}/hdot"], numbers[f"{key}/thetadot"] = row.hdot, row.thetadot
    for index in range(quick_population(root)):
        cell = read_table(results / f"tracking/default/cell_{index:03d}_beat.parquet")[0].iloc[0]
        for column in BEAT_COLUMNS:
            numbers[f"beat/{cell['cell']}/{column}"] = cell[column]
    for name in pd.read_csv(results / "tables/long_time.csv")["run"]:  # the run's runs and sweep values
        trajectory, provenance = read_table(run_table_path(name, root=results))
        summary = run_summary(swimmer_of(provenance["parameters"]), trajectory)
        for column in ("outcome", "final_h", "final_theta_over_pi", "final_roll_over_pi", "duration"):
            numbers[f"long_time/{name}/{column}"] = summary[column]
    for path in sorted((results / "population" / "default").glob("*.parquet")):
        row = read_table(path)[0].iloc[0]
        for column in ("status", "outcome", "time_to_contact_s", "contact_theta_over_pi"):
            if isinstance(row[column], str) or np.isfinite(row[column]):  # NaN: not simulated, or no contact
                numbers[f"population/{row['cell']}/{column}"] = row[column]
    return {key: value if isinstance(value, str) else float(value) for key, value in numbers.items()}


def differences(numbers, reference, *, rtol, atol):
    """Names whose value differs from the reference beyond |a − b| ≤ atol + rtol |b| (text:
    exactly), or that only one side has, with both values."""
    found = []
    for key in sorted(set(numbers) | set(reference)):
        ours, theirs = numbers.get(key), reference.get(key)
        if ours is None or theirs is None or isinstance(theirs, str) or isinstance(ours, str):
            if ours != theirs:
                found.append((key, ours, theirs))
        elif not abs(ours - theirs) <= atol + rtol * abs(theirs):
            found.append((key, ours, theirs))
    return found


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "workflow"))
    values = key_numbers(sys.argv[1])
    REFERENCE.write_text(json.dumps(values, indent=1, sort_keys=True) + "\n")
    print(f"{len(values)} values written to {REFERENCE}")
