"""The workflow end to end: the quick configuration in a temporary copy of the repository,
a second dry run with nothing to do, config validation before any job, and the linter."""

import os
import re

import cv2
import pandas as pd
import pytest
import yaml

from conftest import REPO, missing_tools, snakemake

pytestmark = pytest.mark.workflow

PRODUCTS = ["results/figures/virtual_promastigote.png", "results/figures/configuration_and_drag.pdf",
            "results/tables/solver_validation.csv",
            "results/figures/solver_convergence.png", "results/trajectories/free_swimming.parquet",
            "results/movies/free_swimming.mp4", "results/figures/video_frames.png",
            "results/figures/fourier_spectrum.png", "results/figures/model_beat_vs_data.png",
            "results/tables/beat_parameters.csv", "results/tables/beat_parameters.tex",
            "results/tables/tracking_accuracy.csv", "results/tables/drag_difference.csv",
            "results/tables/drag_difference.tex", "results/tables/drag_difference_comparison.csv",
            "results/tables/phase_planes.csv",
            *(f"results/figures/phase_plane_{plane}.pdf"
              for plane in ("puller", "puller_zoom", "pusher", "reduced_puller", "reduced_pusher")),
            "results/figures/long_time_trajectory.pdf", "results/figures/beat_plane_alignment.pdf",
            "results/tables/long_time.csv", "results/tables/long_time.tex", "results/tables/sweep_ends.csv",
            "results/trajectories/beat_plane_tilt_rates.parquet", "results/paper/values.tex",
            *(f"results/movies/{run}.mp4" for run in ("collision", "deflection_passive", "puller_parallel",
                                                      "pusher_parallel")),
            *(f"results/figures/sweep_{sweep}.pdf"
              for sweep in ("body_length_repulsive", "body_length_passive", "aspect_ratio", "wall_force"))]


def test_quick_config_builds_every_product(quick_run):
    for product in PRODUCTS:
        path = quick_run / product
        assert path.is_file() and path.stat().st_size > 0, product
    for log in (quick_run / "results" / "logs").glob("*.log"):
        assert "Traceback" not in log.read_text(), log.name


def test_paper_reads_its_numbers_from_the_results(quick_run):
    """The values file holds the tables' cells; with TeX Live, `all` typesets the note with
    every figure (a page count well above the text's own)."""
    values = (quick_run / "results/paper/values.tex").read_text()
    assert r"\lsv@def{long_time/collision/outcome}{contact}" in values
    assert r"\lsv@def{config/swimmer/flagellum_bands}{11}" in values
    pdf = quick_run / "results/paper/ms.pdf"
    if missing_tools("latexmk", "pdflatex"):
        assert not pdf.exists()
        return
    log = (quick_run / "results/paper/ms.log").read_text(errors="replace")  # pdflatex's last pass
    pages = re.findall(r"Output written on \S*ms\.pdf \((\d+) pages", log)
    assert pdf.is_file() and pages and int(pages[-1]) >= 5
    assert "undefined" not in log.lower(), "a reference or citation is undefined"


def test_report_groups_every_figure_and_table_by_section(quick_run):
    run = snakemake("--report", "results/report.html", "--configfile", "config/quick.yaml", cwd=quick_run)
    assert run.returncode == 0, run.stderr[-4000:]
    html = (quick_run / "results/report.html").read_text()
    for section in ("Methods: videomicroscopy", "Results: swimming without a surface force",
                    "Appendix C: effects of body morphology"):
        assert section in html
    for product in ("phase_plane_pusher.pdf", "drag_difference.csv", "sweep_wall_force.pdf", "long_time.csv"):
        assert product in html


def test_pusher_plane_is_the_reversed_puller_plane(quick_run):
    """Computed from its own beat in its own jobs, the pusher's field is the puller's negated,
    to the round-off of the phase differences relative to the instantaneous velocities,
    which are O(1) in these units (speed ≈ 1.6, rotation rate ≈ 2.4): 1e-9 absolute."""
    from leishsim.io import read_table

    for puller, pusher in (("puller", "pusher"), ("reduced_puller", "reduced_pusher")):
        pulling = read_table(quick_run / f"results/phase_planes/{puller}.parquet")[0]
        pushing = read_table(quick_run / f"results/phase_planes/{pusher}.parquet")[0]
        assert (pulling["masked"] == pushing["masked"]).all() and (~pulling["masked"]).any()
        for column in ("hdot", "thetadot"):
            assert (pulling[column] + pushing[column]).abs().max() < 1e-9


def test_drag_table_marks_cells_through_the_wall(quick_run):
    table = pd.read_csv(quick_run / "results/tables/drag_difference.csv")
    through = table["min_gap"] <= 0
    assert through.any() and table.loc[through, "drag_difference"].isna().all()
    assert (table.loc[~through, "drag_difference"] > 0).all()
    assert r"$\cdot$" in (quick_run / "results/tables/drag_difference.tex").read_text()
    assert table["published"].notna().sum() == 28  # the quick grid is the original's
    comparison = pd.read_csv(quick_run / "results/tables/drag_difference_comparison.csv").set_index("part")
    assert (comparison[["cells", "omitted_by_both", "omitted_by_one"]].sum(axis=1) == 16).all()


def test_long_time_table_lists_every_run_with_an_outcome(quick_run):
    from leishsim.analysis.long_time import OUTCOMES

    table = pd.read_csv(quick_run / "results/tables/long_time.csv")
    assert len(table) == 11 + 8  # the quick config's runs and sweep values
    assert table["outcome"].isin(OUTCOMES).all()
    collision = table.set_index("run").loc["collision"]
    assert collision["outcome"] == "contact" and collision["contact_part"] == "flagellum"
    assert collision["contact_distance_from_tip"] < 0.1  # head-on, the tip touches first


def test_second_dry_run_has_nothing_to_do(quick_run):
    run = snakemake("all", "-n", "--configfile", "config/quick.yaml", cwd=quick_run)
    assert run.returncode == 0, run.stderr[-4000:]
    assert "Nothing to be done" in run.stdout + run.stderr


def test_restyling_a_figure_reruns_only_its_plot(quick_run):
    """Editing the plotting code marks the figure for rerun, never the mesh it reads."""
    source = quick_run / "workflow" / "leishsim" / "plots" / "virtual_promastigote.py"
    original, before = source.read_text(), source.stat()
    try:
        source.write_text(original + "# restyled\n")
        run = snakemake("all", "-n", "--configfile", "config/quick.yaml", cwd=quick_run)
    finally:
        source.write_text(original)
        os.utime(source, ns=(before.st_atime_ns, before.st_mtime_ns))
    assert run.returncode == 0, run.stderr[-4000:]
    jobs = run.stdout + run.stderr
    assert "rule virtual_promastigote_figure" in jobs
    assert "rule virtual_promastigote_mesh" not in jobs


def config_error(tmp_path, overrides):
    configfile = tmp_path / "bad.yaml"
    configfile.write_text(yaml.safe_dump(overrides))
    run = snakemake("all", "-n", "--configfile", str(configfile), cwd=REPO)
    assert run.returncode != 0
    return run.stdout + run.stderr


def test_unknown_config_key_is_named_before_any_job(tmp_path):
    message = config_error(tmp_path, {"swimmer": {"body_lenght": 1.0}})
    assert "body_lenght" in message
    assert "Job stats" not in message


def test_ill_typed_config_key_is_named_before_any_job(tmp_path):
    message = config_error(tmp_path, {"swimmer": {"body_subdivisions": "two"}})
    assert "body_subdivisions" in message and "integer" in message
    assert "Job stats" not in message


def test_lint_reports_nothing():
    run = snakemake("--lint", cwd=REPO)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Lints for" not in run.stdout + run.stderr, run.stdout + run.stderr


def test_a_users_own_video_is_analysed_end_to_end(quick_run):
    """A lossy Motion-JPEG AVI in a style the synthesiser does not use by default (finer
    pixels, 400 frames/s, dimmer and steeper illumination, short exposure), listed in the
    config's ``videos`` table, comes out in results/tables/user_videos.csv."""
    from dataclasses import replace

    from leishsim.video.synth import CellParameters, Imaging, beat_parameters, render_video

    cell = replace(CellParameters(), frequency_hz=24.0, initial_base_um=(30.0, 24.0))
    imaging = Imaging(fps=400.0, n_frames=200, um_per_px=0.18, background=110.0, illumination_gradient=0.25,
                      exposure=0.2, photons_per_level=12.0)
    frames, _ = render_video(cell, imaging, seed=11)
    path = quick_run / "data" / "own_cell.avi"
    path.parent.mkdir()
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 400.0, frames.shape[:0:-1], False)
    for frame in frames:
        writer.write(frame)
    writer.release()
    own = quick_run / "own.yaml"
    own.write_text(yaml.safe_dump({"videos": [{"name": "own_cell", "path": "data/own_cell.avi", "fps": 400.0,
                                               "um_per_px": 0.18, "condition": "wild type"}]}))
    run = snakemake("results/tables/user_videos.csv", "--cores", "2", "--configfile", "config/quick.yaml",
                    str(own), cwd=quick_run)
    assert run.returncode == 0, run.stderr[-4000:]
    table = pd.read_csv(quick_run / "results" / "tables" / "user_videos.csv")
    row = table.iloc[0]
    assert row["cell"] == "own_cell" and row["condition"] == "wild type" and row["status"] == "analysed"
    truth = beat_parameters(cell)
    assert abs(row["frequency_hz"] / truth["frequency_hz"] - 1) < 0.01
    assert abs(row["wavelength_um"] / truth["wavelength_um"] - 1) < 0.05


def test_an_unreadable_user_video_stops_with_its_name(quick_run, tmp_path):
    broken = quick_run / "broken.avi"
    broken.write_bytes(b"not a video")
    own = tmp_path / "broken.yaml"
    own.write_text(yaml.safe_dump({"videos": [{"name": "broken", "path": str(broken), "fps": 200.0,
                                               "um_per_px": 0.2, "condition": "x"}]}))
    run = snakemake("results/tables/user_videos.csv", "--cores", "1", "--configfile", "config/quick.yaml",
                    str(own), cwd=quick_run)
    assert run.returncode != 0
    log = (quick_run / "results" / "logs" / "track_video" / "user_broken.log").read_text()
    assert "broken.avi" in log and "VideoError" in log
