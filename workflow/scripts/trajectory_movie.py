"""Render a trajectory as a movie of the beating swimmer (lab frame, beat plane)."""

from leishsim.analysis.runs import swimmer_of
from leishsim.dynamics.integrate import trajectory_state
from leishsim.io import read_table
from leishsim.plots.movie import render_frames, write_mp4
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    trajectory, provenance = read_table(snakemake.input.trajectory)
    cell = swimmer_of(provenance["parameters"])
    meshes, paths = [], []
    for k, (_, row) in enumerate(trajectory.iterrows()):
        t, x0, orientation = trajectory_state(row)
        body = cell.body.transformed(orientation, x0)
        flagellum = cell.flagellum(cell.beat.phase(t)).transformed(orientation, x0)
        meshes.append({"body": body, "flagellum": flagellum})
        paths.append(trajectory[["x0_1", "x0_2"]].to_numpy()[: k + 1])
    frames = render_frames(meshes, paths, wall=params.wall)
    write_mp4(frames, snakemake.output[0], fps=params.fps)
