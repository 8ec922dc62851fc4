"""Sample trajectories and fixed points of a phase plane's interpolated field."""

from leishsim.analysis.phase_portrait import PlanarField, fixed_points, sample_trajectories
from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    frame, provenance = read_table(snakemake.input.field)
    field = PlanarField.from_frame(frame)
    paths = sample_trajectories(field, params.starts, duration=params.duration, step=params.step)
    points = fixed_points(field)
    print(paths.groupby("trajectory").tail(1).to_string())
    print(points.to_string() if len(points) else "no fixed points")
    parameters = {"field": provenance["parameters_sha256"], "starts": params.starts,
                  "duration": params.duration, "step": params.step}
    write_table(paths, snakemake.output.trajectories, parameters=parameters)
    write_table(points, snakemake.output.fixed_points, parameters=parameters)
