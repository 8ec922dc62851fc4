"""Tabulate the key numbers of every phase plane: errors, fixed points, trajectory ends."""

import pandas as pd

from leishsim.analysis.phase_portrait import plane_summary
from leishsim.io import read_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    rows = []
    inputs = zip(snakemake.params.planes, snakemake.input.fields, snakemake.input.trajectories,
                 snakemake.input.fixed_points)
    for plane, field_path, trajectory_path, points_path in inputs:
        field, provenance = read_table(field_path)
        settings = provenance["parameters"]["plane"]
        summary = plane_summary(field, read_table(trajectory_path)[0], read_table(points_path)[0])
        rows.append({"plane": plane, "mode": settings["mode"], "body_volume_factor": settings["body_volume_factor"],
                     "n_phases": provenance["parameters"]["n_phases"], **summary})
    table = pd.DataFrame(rows)
    print(table.T.to_string())
    table.to_csv(snakemake.output[0], index=False, float_format="%.6g")
