"""The workflow end to end: the quick configuration in a temporary copy of the repository,
a second dry run with nothing to do, config validation before any job, and the linter."""

import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pandas as pd
import pytest
import yaml
from leishsim.import_closure import closure_sha256

from conftest import REPO, TEX_TOOLS, codec_of, copy_workflow, job_counts, path_without, requires_tex, snakemake

pytestmark = pytest.mark.workflow

PRODUCTS = ["results/figures/virtual_promastigote.png", "results/figures/configuration_and_drag.pdf",
            "results/tables/solver_validation.csv",
            "results/figures/solver_convergence.png", "results/trajectories/free_swimming.parquet",
            "results/movies/free_swimming.webm", "results/figures/video_frames.png",
            "results/figures/fourier_spectrum.png", "results/figures/model_beat_vs_data.png",
            "results/tables/beat_parameters.csv", "results/tables/beat_parameters.tex",
            "results/tables/tracking_accuracy.csv", "results/tables/drag_difference.csv",
            "results/tables/drag_difference.tex", "results/tables/drag_difference_comparison.csv",
            "results/tables/phase_planes.csv",
            *(f"results/figures/phase_plane_{plane}.pdf"
              for plane in ("puller", "puller_zoom", "pusher", "reduced_puller", "reduced_pusher")),
            "results/figures/long_time_trajectory.pdf", "results/figures/beat_plane_alignment.pdf",
            "results/figures/pusher_near_wall.pdf", "results/tables/long_time_step_check.csv",
            "results/tables/long_time.csv", "results/tables/long_time.tex", "results/tables/sweep_ends.csv",
            "results/trajectories/beat_plane_roll_rates.parquet", "results/paper/values.tex",
            *(f"results/movies/{run}.webm" for run in ("collision", "deflection_passive", "puller_parallel",
                                                      "pusher_parallel")),
            *(f"results/figures/sweep_{sweep}.pdf"
              for sweep in ("body_length_repulsive", "body_length_passive", "aspect_ratio", "wall_force")),
            "results/tables/population_behaviour.csv", "results/tables/population_summary.csv",
            "results/figures/population_behaviour.pdf", "results/tables/findings.csv", "results/tables/findings.tex"]


def test_quick_config_builds_every_product(quick_run):
    for product in PRODUCTS:
        path = quick_run / product
        assert path.is_file() and path.stat().st_size > 0, product
    for log in (quick_run / "results" / "logs").rglob("*.log"):
        assert "Traceback" not in log.read_text(), log.name
    for movie in (quick_run / "results" / "movies").glob("*"):
        assert codec_of(movie) == ("webm", "V_VP9"), movie.name  # the report's browsers play it


def test_paper_reads_its_numbers_from_the_results(quick_run):
    """The values file holds the tables' cells, with or without TeX Live."""
    values = (quick_run / "results/paper/values.tex").read_text()
    assert r"\lsv@def{long_time/collision/outcome}{contact}" in values
    assert r"\lsv@def{config/swimmer/flagellum_bands}{11}" in values
    assert r"\lsv@def{study_window/end}{40}" in values and r"\lsv@def{findings/f1/verdict}{reproduced}" in values


@requires_tex
def test_paper_is_typeset_with_every_figure(quick_run):
    """With TeX Live, `all` typesets the note with every figure (a page count well above the
    text's own) and no undefined reference."""
    pdf = quick_run / "results/paper/ms.pdf"
    log = (quick_run / "results/paper/ms.log").read_text(errors="replace")  # pdflatex's last pass
    pages = re.findall(r"Output written on \S*ms\.pdf \((\d+) pages", log)
    assert pdf.is_file() and pages and int(pages[-1]) >= 5
    assert "undefined" not in log.lower(), "a reference or citation is undefined"


def test_report_groups_every_figure_and_table_by_section(quick_run):
    run = snakemake("--report", "results/report.html", "--configfile", "config/quick.yaml", cwd=quick_run)
    assert run.returncode == 0, run.stderr[-4000:]
    html = (quick_run / "results/report.html").read_text()
    for section in ("Methods: videomicroscopy", "Results: swimming without a surface force",
                    "Appendix C: effects of body morphology", "Comparison with the study"):
        assert section in html
    for product in ("phase_plane_pusher.pdf", "drag_difference.csv", "sweep_wall_force.pdf", "long_time.csv"):
        assert product in html


def test_pusher_planes_are_derived_from_their_puller_twins(quick_run):
    """The pusher planes share the puller planes' bodies and grids, so they are derived, not
    solved: the puller's field negated (tests/validation/test_phase_plane.py checks the
    identity on points solved from both beats), with the source in the provenance."""
    from leishsim.io import read_table

    for puller, pusher in (("puller", "pusher"), ("reduced_puller", "reduced_pusher")):
        pulling, source = read_table(quick_run / f"results/phase_planes/{puller}.parquet")
        pushing, provenance = read_table(quick_run / f"results/phase_planes/{pusher}.parquet")
        assert provenance["parameters"]["time_reversed_from"] == {"plane": puller,
                                                                  "parameters_sha256": source["parameters_sha256"]}
        assert provenance["parameters"]["plane"]["mode"] == "pusher"
        assert (pulling["masked"] == pushing["masked"]).all() and (~pulling["masked"]).any()
        for column in ("hdot", "thetadot"):
            assert (pulling[column] == -pushing[column]).sum() == (~pulling["masked"]).sum()
        assert not (quick_run / f"results/phase_planes/{pusher}").exists()  # no chunk job of its own


def test_drag_table_marks_cells_through_the_wall(quick_run):
    table = pd.read_csv(quick_run / "results/tables/drag_difference.csv")
    through = table["min_gap"] <= 0
    assert through.any() and table.loc[through, "drag_difference"].isna().all()
    assert (table.loc[through, "status"] == "inside the wall").all()
    assert (table.loc[~through, "status"] == "computed").all()
    log = (quick_run / "results/logs/drag_difference.log").read_text()
    assert log.count("the cell is marked 'inside the wall'") == through.sum()
    assert (table.loc[~through, "drag_difference"] > 0).all()
    assert r"$\cdot$" in (quick_run / "results/tables/drag_difference.tex").read_text()
    assert set(table["elements"]) == {"curved", "flat"}
    for _, elements in table.groupby("elements"):
        assert elements["published"].notna().sum() == 28  # the quick grid is the original's
    comparison = pd.read_csv(quick_run / "results/tables/drag_difference_comparison.csv")
    assert len(comparison) == 4  # two element geometries, two parts
    assert (comparison[["cells", "omitted_by_both", "omitted_by_one"]].sum(axis=1) == 16).all()


def test_near_contact_verdict_tells_resolved_rates_from_unresolved_ones(quick_run):
    """The near-contact study's verdict at the quick config's settings: three coarse flagellum
    meshes (6 x 11 to 10 x 19) and two phases, tolerance 1 %. θ̇ converges wherever no phase of the
    beat comes within ``refine_below_gap`` of the wall; ḣ of the two configurations whose flagellum
    nearly touches does not (its finest mesh more than 1 % from the extrapolation, or no observed
    order), and the verdict says so. (The paper config's five meshes converge every row.)"""
    table = pd.read_csv(quick_run / "results/tables/near_contact_convergence.csv")
    settings = yaml.safe_load((quick_run / "config" / "config.yaml").read_text())["validation"]["near_contact"]
    tolerance = settings["tolerance"]
    clear_turning = table[(table["near_phases"] == 0) & (table["rate"] == "thetadot")]
    assert len(clear_turning) == 4 and clear_turning["converged"].all(), clear_turning
    touching_approach = table[(table["near_phases"] > 0) & (table["rate"] == "hdot")]
    assert len(touching_approach) == 2 and not touching_approach["converged"].any(), touching_approach
    criterion = (table["finest_error"] <= tolerance) & (table["quadrature_effect"] <= tolerance)
    assert (table["converged"] == criterion).all()


def test_long_time_table_lists_every_run_with_an_outcome(quick_run):
    from leishsim.analysis.long_time import OUTCOMES

    table = pd.read_csv(quick_run / "results/tables/long_time.csv")
    quick = yaml.safe_load((quick_run / "config" / "quick.yaml").read_text())
    runs = len(quick["long_time"]["runs"]) + sum(len(sweep["values"]) for sweep in quick["sweeps"].values())
    assert runs > 30 and len(table) == runs  # every run and sweep value of the quick config
    assert table["outcome"].isin(OUTCOMES).all()
    collision = table.set_index("run").loc["collision"]
    assert collision["outcome"] == "contact" and collision["contact_part"] == "flagellum"
    assert collision["contact_distance_from_tip"] < 0.1  # head-on, the tip touches first


def test_population_table_has_a_row_per_sampled_cell_with_its_outcome_or_reason(quick_run):
    from leishsim.analysis.long_time import OUTCOMES
    from leishsim.io import read_table

    table = pd.read_csv(quick_run / "results/tables/population_behaviour.csv").set_index("cell")
    assert list(table.index) == ["cell_000", "cell_001", "cell_002"]  # population_runs.cells of quick.yaml
    refused = table.loc["cell_000"]  # drawn at 1.04 flagellum radii
    assert refused["status"].startswith("not simulated: the beat bends the flagellum")
    assert refused["bend_radius_um"] < 0.225  # 1.5 radii of the 0.3 µm flagellum
    simulated = table.drop(index="cell_000")
    assert (simulated["status"] == "simulated").all() and simulated["outcome"].isin(OUTCOMES).all()
    for cell, row in simulated.iterrows():
        tracked = read_table(quick_run / f"results/tracking/default/{cell}_beat.parquet")[0].iloc[0]
        assert row["amplitude_um"] == pytest.approx(tracked["amplitude_um"], rel=1e-5)
        assert row["amplitude_se_um"] == pytest.approx(tracked["amplitude_se_um"], rel=1e-5)
        assert row["amplitude_se_um"] > 0
        trajectory, provenance = read_table(quick_run / f"results/trajectories/population/default/{cell}.parquet")
        assert provenance["parameters"]["measured"]["cell"] == cell and len(trajectory) > 2
    summary = pd.read_csv(quick_run / "results/tables/population_summary.csv").set_index("quantity")["value"]
    assert summary["cells"] == 3 and summary["simulated"] == 2 and summary["not_simulated_bend_too_tight"] == 1
    fractions = [summary[f"{outcome.replace(' ', '_')}_fraction"] for outcome in OUTCOMES]
    assert sum(fractions) == pytest.approx(1.0)
    assert summary["contact_fraction_low"] <= summary["contact_fraction"] <= summary["contact_fraction_high"]


def test_without_tex_all_builds_everything_but_the_pdf(quick_run, tmp_path):
    """With TeX hidden from PATH, `all` rebuilds the values file the paper reads and leaves out
    only the PDF, saying so; naming the PDF fails with the packages to install."""
    root = tmp_path / "workflow"
    shutil.copytree(quick_run, root, symlinks=True)
    for product in ("values.tex", "ms.pdf"):
        (root / "results" / "paper" / product).unlink(missing_ok=True)
    environment = {**os.environ, "PATH": path_without(TEX_TOOLS, tmp_path / "path")}
    assert shutil.which("pdflatex", path=environment["PATH"]) is None
    run = snakemake("all", "--cores", "2", "--configfile", "config/quick.yaml", cwd=root, env=environment)
    assert run.returncode == 0, run.stderr[-4000:]
    assert "skips results/paper/ms.pdf" in run.stderr
    assert (root / "results/paper/values.tex").stat().st_size > 0
    assert not (root / "results/paper/ms.pdf").exists()
    run = snakemake("results/paper/ms.pdf", "--cores", "1", "--configfile", "config/quick.yaml", cwd=root,
                    env=environment)
    assert run.returncode != 0 and "apt-get install latexmk" in run.stdout + run.stderr
    assert not (root / "results/paper/ms.pdf").exists()


def test_a_killed_long_time_run_resumes_from_its_checkpoint(quick_run, tmp_path):
    """The quick collision run, killed (SIGKILL, Snakemake and the job) once it has saved a
    checkpoint, then run again: it goes on from the checkpoint, logs its progress as it goes,
    and its trajectory is the uninterrupted one of the quick run, row for row."""
    from leishsim.io import read_table

    root = copy_workflow(tmp_path / "workflow")
    target = "results/trajectories/collision.parquet"
    checkpoint = root / "results/checkpoints/trajectories/collision.parquet"
    job = subprocess.Popen([sys.executable, "-m", "snakemake", target, "--cores", "1", "--configfile",
                            "config/quick.yaml"], cwd=root, start_new_session=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 600
    while not checkpoint.exists() and job.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(job.pid, signal.SIGKILL)
    job.wait()
    assert checkpoint.exists(), "the job ended before it saved a checkpoint"
    assert not (root / target).exists()
    saved, _ = read_table(checkpoint)
    assert snakemake(target, "--unlock", "--configfile", "config/quick.yaml", cwd=root).returncode == 0
    run = snakemake(target, "--cores", "1", "--configfile", "config/quick.yaml", cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    log = (root / "results/logs/trajectories/collision.log").read_text()
    assert f"resumed from checkpoint {checkpoint.relative_to(root)} at t = {saved['t'].iloc[-1]:.6g}" in log
    assert re.search(r"trajectory: [\d.]+ of [\d.]+ time units \([\d.]+ %\), steps \d+, gap", log)
    assert not checkpoint.exists()  # removed once the trajectory is written
    resumed, _ = read_table(root / target)
    uninterrupted, _ = read_table(quick_run / target)
    assert len(saved) < len(resumed)
    pd.testing.assert_frame_equal(resumed, uninterrupted, check_exact=True)


def test_runs_that_differ_in_their_force_alone_go_on_from_their_shared_approach(quick_run, tmp_path):
    """Every approach of the quick run is gone on from by two runs or more, whose provenance
    names it; a run with the force so built is, row for row, the run simulated from its start
    (on one thread, as the job ran: the order of the sums is the thread count's)."""
    from leishsim.io import read_table

    resumed = {}
    for path in [*(quick_run / "results/trajectories").glob("*.parquet"), *(quick_run / "results/sweeps").glob("*/*")]:
        table, provenance = read_table(path)
        if "resumed_from" in provenance["parameters"]:
            resumed.setdefault(provenance["parameters"]["resumed_from"]["approach"], []).append(
                (table, provenance["parameters"]))
    approaches = sorted((quick_run / "results/approaches").rglob("*.parquet"))
    assert len(approaches) >= 8
    assert sorted(resumed) == [path.relative_to(quick_run).as_posix() for path in approaches]
    assert all(len(members) >= 2 for members in resumed.values())
    table, parameters = next(member for member in resumed["results/approaches/alignment_tip_roll10_default_force.parquet"]
                             if member[1]["run"]["wall_force"] > 0)
    simulate_alone = ("import json, sys\n"
                      "from leishsim.analysis.run_spec import RunSpec\n"
                      "from leishsim.analysis.runs import run_swimmer, simulate_run\n"
                      "p = json.loads(sys.argv[1])\n"
                      "run = RunSpec.from_config(p['run'])\n"
                      "simulate_run(run_swimmer(p['swimmer'], p['beat'], run), run).to_parquet(sys.argv[2])\n")
    one_thread = dict.fromkeys(("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"), "1")
    alone = tmp_path / "alone.parquet"
    subprocess.run([sys.executable, "-c", simulate_alone, json.dumps(parameters), str(alone)], check=True,
                   env={**os.environ, **one_thread})
    pd.testing.assert_frame_equal(table, pd.read_parquet(alone), check_exact=True)


def test_second_dry_run_has_nothing_to_do(quick_run):
    run = snakemake("all", "-n", "--configfile", "config/quick.yaml", cwd=quick_run)
    assert run.returncode == 0, run.stderr[-4000:]
    assert "Nothing to be done" in run.stdout + run.stderr


def rules_planned_after_editing(root, module):
    """{rule: jobs} that a dry run of `all` plans after a content edit of the package ``module``
    (Snakemake compares checksums, so a bare touch would plan nothing); the edit is undone."""
    source = root / "workflow" / "leishsim" / module
    original, before = source.read_text(), source.stat()
    try:
        source.write_text(original + "# edited\n")
        run = snakemake("all", "-n", "--configfile", "config/quick.yaml", cwd=root)
    finally:
        source.write_text(original)
        os.utime(source, ns=(before.st_atime_ns, before.st_mtime_ns))
    assert run.returncode == 0, run.stderr[-4000:]
    return job_counts(run.stdout)


# The rules downstream of every figure: `all` and the PDF that includes it.
LAST = {"all", "manuscript"}


def test_restyling_a_figure_reruns_only_its_plot(quick_run):
    """Editing the plotting code marks the figure for rerun, never the mesh it reads."""
    planned = rules_planned_after_editing(quick_run, "plots/virtual_promastigote.py")
    assert "virtual_promastigote_figure" in planned and "virtual_promastigote_mesh" not in planned


def test_editing_the_phase_plane_plot_reruns_only_the_phase_plane_figures(quick_run):
    planned = rules_planned_after_editing(quick_run, "plots/phase_plane.py")
    assert set(planned) - LAST == {"phase_plane_figure"} and planned["phase_plane_figure"] == 5


def test_editing_the_waveform_analysis_reruns_the_figures_it_computes(quick_run):
    """video/analysis.py computes the spectrum and the fits behind Figs. 4b and 4c."""
    planned = rules_planned_after_editing(quick_run, "video/analysis.py")
    assert {"track_videos", "fourier_spectrum_figure", "model_beat_figure", "beat_parameters_table"} <= set(planned)
    assert not {"synthesise_videos", "phase_plane_figure", "long_time_run"} & set(planned)


def _imported_package_files(scripts):
    """{script: package files (relative to the repository) in sys.modules after running the
    script's top (its imports) in a fresh interpreter}: the closure as Python sees it, found
    independently of the workflow's static reading of the source."""
    probe = """
import json, sys
from pathlib import Path
result = {}
for script in sys.argv[1:]:
    for name in [name for name in sys.modules if name.split(".")[0] == "leishsim"]:
        del sys.modules[name]
    try:
        exec(compile(Path(script).read_text(), script, "exec"), {"__name__": "__main__"})
    except NameError as error:  # the first use of the injected `snakemake` object
        assert error.name == "snakemake", error
    result[script] = sorted(str(Path(module.__file__).resolve()) for name, module in sys.modules.items()
                            if name.split(".")[0] == "leishsim")
print(json.dumps(result))
"""
    environment = {**os.environ, "PYTHONPATH": str(REPO / "workflow")}
    run = subprocess.run([sys.executable, "-c", probe, *map(str, scripts)], capture_output=True, text=True,
                         env=environment, cwd=REPO, check=True)
    return {script: {str(p.relative_to(REPO)) for p in map(Path, files)}
            for script, files in json.loads(run.stdout.splitlines()[-1]).items()}


def test_every_rule_is_given_the_code_of_exactly_the_package_modules_its_script_imports():
    """Each rule's ``code`` parameter holds the SHA-256 of every package file its script imports,
    directly or through other package modules, and of no other (every rule with a script: the
    PDF's, the loop-made video batches' and the users' videos' included); the closure is checked
    against the modules Python loads when it runs the script's imports."""
    scripts = set()
    for smk in (REPO / "workflow" / "rules").glob("*.smk"):
        for block in re.split(r"^(?= *rule\b)", smk.read_text(), flags=re.MULTILINE):
            script = re.search(r'^ +script:\n\s+"\.\./scripts/(\w+\.py)"', block, re.MULTILINE)
            if script:
                assert re.findall(r'\bcode=script_code\("(\w+\.py)"\)', block) == [script.group(1)], \
                    f"{smk.name}: {block.splitlines()[0]}"
                scripts.add(REPO / "workflow" / "scripts" / script.group(1))
    assert len(scripts) > 30
    imported = _imported_package_files(sorted(scripts))
    for script in scripts:
        code = closure_sha256(script, REPO / "workflow" / "leishsim", REPO)
        assert set(code) == imported[str(script)], script.name
        assert all(digest == hashlib.sha256((REPO / path).read_bytes()).hexdigest() for path, digest in code.items())


def config_error(tmp_path, overrides):
    configfile = tmp_path / "bad.yaml"
    configfile.write_text(yaml.safe_dump(overrides))
    run = snakemake("all", "-n", "--configfile", str(configfile), cwd=REPO)
    assert run.returncode != 0
    return run.stdout + run.stderr


def test_unknown_config_key_is_named_before_any_job(tmp_path):
    message = config_error(tmp_path, {"swimmer": {"body_lenght": 1.0}})
    assert "unknown config key 'body_lenght' under swimmer" in message and "body_length" in message
    assert "Job stats" not in message


def test_unknown_top_level_key_is_named_in_a_few_lines(tmp_path):
    """Not under a print of the whole schema and merged config."""
    message = config_error(tmp_path, {"swimer": {"body_length": 1.0}})
    assert "unknown config key 'swimer' at the top level" in message
    assert "allowed keys there: beat," in message
    assert len(message.splitlines()) < 12, message


def test_a_beat_without_amplitude_is_refused(tmp_path):
    """It would give a motionless cell and an all-zero phase plane without a word."""
    message = config_error(tmp_path, {"beat": {"amplitude": 0}})
    assert "config key beat.amplitude = 0" in message and "allowed: number, > 0" in message
    assert len(message.splitlines()) < 12, message


def test_ill_typed_config_key_is_named_before_any_job(tmp_path):
    message = config_error(tmp_path, {"swimmer": {"body_subdivisions": "two"}})
    assert "config key swimmer.body_subdivisions = \"two\"" in message and "allowed: integer" in message
    assert "Job stats" not in message


def test_a_figure_cell_outside_the_population_is_named(tmp_path):
    message = config_error(tmp_path, {"video": {"population": 3, "figure_cells": {"sample": "cell_007"}}})
    assert "video.figure_cells names ['cell_007'], not among the video.population = 3" in message
    assert "Job stats" not in message


def _video(name):
    return {"name": name, "path": "my.avi", "fps": 100.0, "um_per_px": 0.1, "condition": "mine"}


@pytest.mark.parametrize("overrides, expected", [
    ({"long_time": {"runs": {"collision": {"theta_over_pi": 1.7}}}},
     ["config key long_time.runs.collision.theta_over_pi = 1.7", "≤ 1"]),
    ({"long_time": {"runs": {"collision": {"roll_over_pi": 1000}}}},
     ["config key long_time.runs.collision.roll_over_pi = 1000", "≤ 1"]),
    ({"long_time": {"runs": {"collision": {"theta_over_pi": 0.02, "h": 0.1}}}},
     ["config key long_time.runs.collision = ", "into the wall at the start", "allowed: h above"]),
    ({"long_time": {"runs": {"collision": {"theta_over_pi": 0.5, "h": 0.25}}}},
     ["config key long_time.runs.collision = ", "within its first beat", "or a wall_force > 0"]),
    ({"phase_planes": {"planes": {"puller": {"h": {"start": 0.01, "stop": 0.05, "points": 3}}}}},
     ["config key phase_planes.planes.puller.h = ", "every point of the grid reaches the wall", "allowed: a grid"]),
    ({"phase_planes": {"planes": {"puller": {"h": {"start": 2.0, "stop": 0.6, "points": 5}}}}},
     ["config key phase_planes.planes.puller.h = ", "the grid's stop is below its start", "allowed: stop ≥ start"]),
    ({"phase_planes": {"planes": {"puller": {"starts": [[0.5, 2.0], [0.5, 10.0]]}}}},
     ["config key phase_planes.planes.puller.starts = ", "1 trajectory start(s) outside the plane's grid, first [0.5, 10.0]",
      "allowed: [θ/π, h] with θ/π in [0, 1] and h in [0.3, 3]"]),
    ({"phase_planes": {"planes": {}}}, ["bad.yaml: phase_planes.planes set to {}", "merge key by key"]),
    ({"long_time": {"movies": ["collision", "colision"]}},
     ["config key long_time.movies = [\"colision\"]: names runs that long_time.runs does not define"]),
    ({"videos": [_video("mine"), _video("mine")]},
     ["config key videos[].name = [\"mine\"]: given to more than one video", "a name of its own"]),
    ({"videos": [_video("..")]}, ["config key videos[0].name = \"..\"", "does not match"]),
    ({"videos": [_video("-")]}, ["config key videos[0].name = \"-\"", "does not match"]),
    ({"validation": {"near_contact": {"refined_quadrature": {"joint_factor": 30.0}}}},
     ["config key validation.near_contact.refined_quadrature = ", "joint_factor must be positive and at most "
      "image_far_factor", "allowed: changes to {"]),
])
def test_a_bad_config_value_is_refused_before_any_job(tmp_path, overrides, expected):
    """What a job would reject, or would run silently (a start in the wall, an angle of 1.7π,
    a plane with no point to solve, two videos writing one file), is named when the
    config is read: the key, the value and what is allowed, in a few lines."""
    message = config_error(tmp_path, overrides)
    assert all(part in message for part in expected), message
    assert "Job stats" not in message and len(message.splitlines()) < 16, message


def test_lint_reports_nothing():
    run = snakemake("--lint", cwd=REPO)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Lints for" not in run.stdout + run.stderr, run.stdout + run.stderr


def test_a_users_own_video_is_analysed_end_to_end(quick_run):
    """A lossy Motion-JPEG AVI in a style the synthesiser does not use by default (finer
    pixels, 400 frames/s, dimmer and steeper illumination, short exposure), listed in the
    config's ``videos`` table, comes out in results/tables/user_videos.csv and is simulated as itself."""
    from dataclasses import replace

    from leishsim.io import read_table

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
    run = snakemake("results/tables/user_videos.csv", "results/population/user/own_cell.parquet", "--cores", "2",
                    "--configfile", "config/quick.yaml", str(own), cwd=quick_run)
    assert run.returncode == 0, run.stderr[-4000:]
    table = pd.read_csv(quick_run / "results" / "tables" / "user_videos.csv")
    row = table.iloc[0]
    assert row["cell"] == "own_cell" and row["condition"] == "wild type" and row["status"] == "analysed"
    truth = beat_parameters(cell)
    assert abs(row["frequency_hz"] / truth["frequency_hz"] - 1) < 0.01
    assert abs(row["wavelength_um"] / truth["wavelength_um"] - 1) < 0.05
    # and the cell is simulated as itself (the study's mean cell bends within the mesh rule)
    simulated = read_table(quick_run / "results" / "population" / "user" / "own_cell.parquet")[0].iloc[0]
    tracked = read_table(quick_run / "results" / "tracking" / "user" / "own_cell_beat.parquet")[0].iloc[0]
    assert simulated["source"] == "user" and simulated["status"] == "simulated"
    assert simulated["frequency_hz"] == tracked["frequency_hz"]


def reason_read_last(run):
    """The failed jobs' reasons at the end of a failed run's terminal output, after Snakemake's
    report of the failed jobs; only Snakemake's closing lines may follow them."""
    lines = run.stderr.rstrip().splitlines()
    assert run.returncode != 0
    start = max(i for i, line in enumerate(lines) if line.startswith("Why the run failed"))
    assert start > max(i for i, line in enumerate(lines) if line.startswith("Error in rule"))
    reasons = [line.strip() for line in lines[start + 1:] if line.startswith("  ")]
    closing = lines[start + 1 + len(reasons):]
    assert all(line.startswith(("Complete log", "Elapsed time", "WorkflowError", "At least one job"))
               for line in closing), closing
    return reasons


def _not_a_video(path):
    path.write_bytes(b"not a video")


def _cut_in_half(path):
    """256 frames of noise as an FFV1 AVI, the copy cut at half its bytes."""
    from leishsim.video.io import write_avi

    write_avi(path, np.random.default_rng(3).integers(0, 256, (256, 48, 64)).astype(np.uint8), fps=200)
    path.write_bytes(path.read_bytes()[:path.stat().st_size // 2])


@pytest.mark.parametrize("damage, expected", [
    (_not_a_video, "VideoError: {path}: OpenCV cannot open the video"),
    (_cut_in_half, "DamagedVideo: {path}: damaged: frames 1\\d\\d–256 of 256 unreadable"),
])
def test_an_unreadable_or_damaged_user_video_stops_with_its_name_read_last(quick_run, tmp_path, damage, expected):
    """Not a plain "analysed" on the 127 frames of 256 that decode; the reason is the last
    thing the run prints, not buried under Snakemake's report."""
    video = tmp_path / "cell.avi"
    damage(video)
    own = tmp_path / "own.yaml"
    own.write_text(yaml.safe_dump({"videos": [{"name": "cell", "path": str(video), "fps": 200.0,
                                               "um_per_px": 0.2, "condition": "x"}]}))
    run = snakemake("results/tables/user_videos.csv", "--cores", "1", "--configfile", "config/quick.yaml",
                    str(own), cwd=quick_run)
    reasons = reason_read_last(run)
    assert len(reasons) == 1 and re.fullmatch(
        "leishsim, rule track_user_video: " + expected.format(path=re.escape(str(video))) + ".*", reasons[0]), reasons
    assert "Traceback" not in run.stderr
    log = (quick_run / "results" / "logs" / "track_video" / "user_cell.log").read_text()
    assert "Traceback" in log and log.splitlines()[-1] == reasons[0]
    assert not (quick_run / "results" / "tracking" / "user" / "cell_beat.parquet").exists()


def test_a_damaged_intermediate_is_named_with_the_command_that_rebuilds_it(quick_run, tmp_path):
    """A mesh cut in half: the figure that reads it fails naming the file and the command, and
    fails again on a rerun (Snakemake does not see the damage); the command rebuilds it."""
    root = tmp_path / "workflow"
    shutil.copytree(quick_run, root, symlinks=True)
    mesh, figure = "results/meshes/virtual_promastigote.parquet", "results/figures/virtual_promastigote.png"
    (root / mesh).write_bytes((root / mesh).read_bytes()[:(root / mesh).stat().st_size // 2])
    (root / figure).unlink()
    command = [figure, "--cores", "1", "--configfile", "config/quick.yaml"]
    for attempt in range(2):
        reasons = reason_read_last(snakemake(*command, cwd=root))
        assert len(reasons) == 1, reasons
        assert reasons[0].startswith(f"leishsim, rule virtual_promastigote_figure: DamagedFile: {mesh}: damaged: "
                                     "not a readable parquet table (")
        assert reasons[0].endswith(f"; {mesh} is a workflow output, to rebuild it: rm {mesh}, then rerun the "
                                   "same snakemake command")
    (root / mesh).unlink()
    run = snakemake(*command, cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    assert (root / figure).stat().st_size > 0


@pytest.mark.parametrize("text, snakemakes, ours", [
    ("- a\n- b\n", "Config file must be given as JSON or YAML with keys at top level", "holds a list"),
    ("7\n", "Config file must be given as JSON or YAML with keys at top level", "holds a single value (7)"),
    ("swimmer: {body_length: [1,\n  beat: 3\n", "Config file is not valid JSON or YAML",
     "line 3, column 1: not valid YAML"),
])
def test_a_config_file_that_is_no_mapping_is_refused_and_named_by_the_documented_check(tmp_path, text, snakemakes,
                                                                                       ours):
    """Snakemake reads --configfile files before the workflow, and its message names no file
    (README, When a run fails); the check the README gives names the file and the line."""
    mine = tmp_path / "mine.yaml"
    mine.write_text(text)
    run = snakemake("-n", "--configfile", "config/quick.yaml", str(mine), cwd=REPO)
    assert run.returncode != 0 and snakemakes in run.stdout + run.stderr and "Job stats" not in run.stdout
    check = subprocess.run([sys.executable, "-m", "leishsim.config_errors", "config/quick.yaml", str(mine)],
                           cwd=REPO, capture_output=True, text=True)
    assert check.returncode == 1 and check.stdout.startswith(f"{mine}") and ours in check.stdout, check.stdout
    assert "`python -m leishsim.config_errors config/quick.yaml mine.yaml`" in (REPO / "README.md").read_text()


def test_the_readmes_recovery_recipes_keep_the_users_config_and_targets():
    """A recipe that dropped --configfile would restart a quick-config user at paper scale."""
    readme = (REPO / "README.md").read_text()
    section = readme.split("## When a run fails")[1].split("\n## ")[0]
    commands = [line.strip() for line in section.splitlines() if line.strip().startswith("snakemake ")]
    assert any("--unlock" in command for command in commands), section
    assert all("--configfile config/quick.yaml mine.yaml" in command for command in commands), commands
    assert all(command.endswith("-- all") for command in commands if "--unlock" not in command), commands


@pytest.mark.parametrize("command_start, config_file", [
    ("snakemake --profile config/profiles/slurm", "config/population_all.yaml"),
    ("snakemake --cores 2 --configfile config/population_sample.yaml", "config/population_sample.yaml"),
])
def test_the_readmes_population_commands_plan_one_job_per_cell_of_their_sample(command_start, config_file):
    """README "Each tracked cell as itself": the 32-cell sample on one machine and every cell of
    the paper's population through the SLURM profile, one population_cell job for each cell of
    the config file's ``population_runs.cells`` (a dry run: no cluster needed)."""
    readme = (REPO / "README.md").read_text()
    section = readme.split("## Each tracked cell as itself")[1].split("\n## ")[0]
    command = re.search(r"```bash\n\s*(" + re.escape(command_start) + r" .*?)\n\s*```", section, re.DOTALL)
    assert command, section
    arguments = command.group(1).replace("\\\n", " ").split()[1:]
    assert "--configfile" in arguments and config_file in arguments, arguments
    run = snakemake("-n", *arguments, cwd=REPO)  # before any "--" that ends the options
    assert run.returncode == 0, run.stderr[-4000:]
    cells = re.findall(r"^rule population_cell:\n(?:    .*\n)*?    wildcards: source=(\w+), cell=(\w+)$", run.stdout,
                       re.MULTILINE)
    sample = yaml.safe_load((REPO / config_file).read_text())["population_runs"]["cells"]
    if config_file == "config/population_all.yaml":
        assert sample == yaml.safe_load((REPO / "config" / "config.yaml").read_text())["video"]["population"]
    assert sorted(cells) == [("default", f"cell_{k:03d}") for k in range(sample)]
