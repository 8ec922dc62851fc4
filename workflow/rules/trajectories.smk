# Swimming simulations and their movies (issue 4: free swimming, Supplementary Movie 1).


rule free_swimming:
    output:
        "results/trajectories/free_swimming.parquet",
    params:
        code=script_code("free_swimming.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        run=config["free_swimming"],
    log:
        "results/logs/free_swimming.log",
    benchmark:
        "results/benchmarks/free_swimming.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/free_swimming.py"


rule free_swimming_movie:
    input:
        trajectory=rules.free_swimming.output[0],
    output:
        report(
            "results/movies/free_swimming.webm",
            caption="../report/free_swimming_movie.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        code=script_code("trajectory_movie.py"),
        fps=config["free_swimming"]["movie_fps"],
        wall=False,
    log:
        "results/logs/free_swimming_movie.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/trajectory_movie.py"


# Long-time runs near the wall (issue 7: Fig. 8, beat-plane alignment, collisions,
# Supplementary Movies 2–5), one job per run.


wildcard_constraints:
    run=RUN_PATTERN,


rule long_time_run:
    input:
        approach=lambda wildcards: shared_approach_table(wildcards.run),
    output:
        run_table_path("{run}"),
    params:
        code=script_code("long_time_run.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        run=lambda wildcards: LONG_TIME_RUNS[wildcards.run].as_config(),
        checkpoint=run_table_path("{run}", root="results/checkpoints"),
        checkpoint_beats=config["long_time"]["checkpoint_beats"],
    log:
        "results/logs/trajectories/{run}.log",
    benchmark:
        "results/benchmarks/trajectories/{run}.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/long_time_run.py"


# The approach shared by runs that differ in their wall force alone (common.smk:
# SHARED_APPROACHES), from which each of them goes on.
rule shared_approach:
    output:
        "results/approaches/{approach}.parquet",
    wildcard_constraints:
        approach=APPROACH_PATTERN,
    params:
        code=script_code("shared_approach.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        run=lambda wildcards: SHARED_APPROACHES[wildcards.approach]["spec"].as_config(),
        stop_gap=lambda wildcards: SHARED_APPROACHES[wildcards.approach]["stop_gap"],
        checkpoint="results/checkpoints/approaches/{approach}.parquet",
        checkpoint_beats=config["long_time"]["checkpoint_beats"],
    log:
        "results/logs/approaches/{approach}.log",
    benchmark:
        "results/benchmarks/approaches/{approach}.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/shared_approach.py"


# A run that is the first part of another (common.smk: PREFIX_SOURCES) is cut from it; the
# rules that simulate give way to this one for those runs.
ruleorder: run_prefix > long_time_run
ruleorder: run_prefix > sweep_member


rule run_prefix:
    input:
        source=prefix_source,
    output:
        "results/{folder}/{prefix}.parquet",
    wildcard_constraints:
        folder="trajectories|sweeps",
        prefix=PREFIX_PATTERN,
    params:
        code=script_code("run_prefix.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        run=lambda wildcards: RUN_SPECS[wildcards.prefix].as_config(),
        source=lambda wildcards: PREFIX_SOURCES[wildcards.prefix],
    log:
        "results/logs/prefixes/{folder}/{prefix}.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/run_prefix.py"


rule long_time_movie:
    input:
        trajectory=rules.long_time_run.output[0],
    output:
        report(
            "results/movies/{run}.webm",
            caption="../report/long_time_movie.rst",
            category=RESULTS_FORCE,
            labels={"run": "{run}"},
        ),
    params:
        code=script_code("trajectory_movie.py"),
        fps=config["long_time"]["movie_fps"],
        wall=True,
    log:
        "results/logs/trajectories/{run}_movie.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/trajectory_movie.py"


rule long_time_figure:
    input:
        runs=long_time_runs(config["long_time"]["trajectory_figure"]),
    output:
        report(
            "results/figures/long_time_trajectory.pdf",
            caption="../report/long_time_trajectory.rst",
            category=RESULTS_FORCE,
        ),
    params:
        code=script_code("long_time_figure.py"),
        names=config["long_time"]["trajectory_figure"],
    log:
        "results/logs/trajectories/long_time_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/long_time_figure.py"


rule beat_plane_roll_rates:
    output:
        "results/trajectories/beat_plane_roll_rates.parquet",
    params:
        code=script_code("beat_plane_roll_rates.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        runs={name: spec.as_config() for name, spec in long_time_specs(ALIGNMENT_RATES["runs"]).items()},
        grid={key: ALIGNMENT_RATES[key] for key in ("theta_over_pi", "h")},
        n_phases=config["phase_planes"]["n_phases"],
        contact_gap=config["phase_planes"]["contact_gap"],
    log:
        "results/logs/trajectories/beat_plane_roll_rates.log",
    benchmark:
        "results/benchmarks/trajectories/beat_plane_roll_rates.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/beat_plane_roll_rates.py"


rule beat_plane_alignment_figure:
    input:
        runs=long_time_runs(config["long_time"]["alignment_figure"]),
        rates=rules.beat_plane_roll_rates.output[0],
    output:
        report(
            "results/figures/beat_plane_alignment.pdf",
            caption="../report/beat_plane_alignment.rst",
            category=RESULTS_ALIGNMENT,
        ),
    params:
        code=script_code("beat_plane_alignment_figure.py"),
        names=config["long_time"]["alignment_figure"],
    log:
        "results/logs/trajectories/beat_plane_alignment_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/beat_plane_alignment_figure.py"


rule pusher_near_wall_figure:
    input:
        runs=long_time_runs(config["long_time"]["pusher_figure"]),
    output:
        report(
            "results/figures/pusher_near_wall.pdf",
            caption="../report/pusher_near_wall.rst",
            category=RESULTS_FORCE,
        ),
    params:
        code=script_code("pusher_near_wall_figure.py"),
        names=config["long_time"]["pusher_figure"],
    log:
        "results/logs/trajectories/pusher_near_wall_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/pusher_near_wall_figure.py"


rule long_time_summary:
    input:
        runs=long_time_runs(LONG_TIME_RUNS),
        sweeps=[member for sweep in SWEEPS for member in sweep_members(sweep)],
        step_check=long_time_runs([name for check in STEP_CHECKS for name in check.values()]),
    output:
        csv=report(
            "results/tables/long_time.csv",
            caption="../report/long_time.rst",
            category=RESULTS_FORCE,
        ),
        tex="results/tables/long_time.tex",
        step_check=report(
            "results/tables/long_time_step_check.csv",
            caption="../report/long_time_step_check.rst",
            category=RESULTS_FORCE,
        ),
        sweep_ends=report(
            "results/tables/sweep_ends.csv",
            caption="../report/sweep_ends.rst",
            category=APPENDIX_MORPHOLOGY,
        ),
    params:
        code=script_code("long_time_summary.py"),
        names=[*LONG_TIME_RUNS, *(name for sweep in SWEEPS for name in sweep_member_names(sweep))],
        sweep_parameters={sweep: settings["parameter"] for sweep, settings in SWEEPS.items()},
        step_checks=STEP_CHECKS,
    log:
        "results/logs/trajectories/long_time_summary.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/long_time_summary.py"
