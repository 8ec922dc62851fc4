"""Render a trajectory as a movie of the beating swimmer (lab frame, beat plane)."""

from leishsim.analysis.long_time import lab_parts
from leishsim.analysis.runs import swimmer_of
from leishsim.io import read_table
from leishsim.plots.movie import render_frames, write_webm
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    trajectory, provenance = read_table(snakemake.input.trajectory)
    cell = swimmer_of(provenance["parameters"])
    positions = trajectory[["x0_1", "x0_2"]].to_numpy()
    meshes = [lab_parts(cell, row) for _, row in trajectory.iterrows()]
    paths = [positions[: k + 1] for k in range(len(trajectory))]
    frames = render_frames(meshes, paths, wall=params.wall)
    write_webm(frames, snakemake.output[0], fps=params.fps)
