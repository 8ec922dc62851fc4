# Morphology and wall-force sweeps (issue 7: Appendix C, Fig. C.1), one job per value.


wildcard_constraints:
    sweep=SWEEP_PATTERN,
    member=r"\d{3}",


rule sweep_member:
    input:
        approach=lambda wildcards: shared_approach_table(f"{wildcards.sweep}/{wildcards.member}"),
    output:
        run_table_path("{sweep}/{member}"),
    params:
        code=script_code("long_time_run.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        run=lambda wildcards: SWEEP_RUNS[wildcards.sweep][int(wildcards.member)].as_config(),
        checkpoint=run_table_path("{sweep}/{member}", root="results/checkpoints"),
        checkpoint_beats=config["long_time"]["checkpoint_beats"],
    log:
        "results/logs/sweeps/{sweep}/{member}.log",
    benchmark:
        "results/benchmarks/sweeps/{sweep}/{member}.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/long_time_run.py"


rule sweep_figure:
    input:
        members=lambda wildcards: sweep_members(wildcards.sweep),
    output:
        report(
            "results/figures/sweep_{sweep}.pdf",
            caption="../report/sweep.rst",
            category=APPENDIX_MORPHOLOGY,
            labels={"sweep": "{sweep}"},
        ),
    params:
        code=script_code("sweep_figure.py"),
        parameter=lambda wildcards: SWEEPS[wildcards.sweep]["parameter"],
        plot=lambda wildcards: SWEEPS[wildcards.sweep]["plot"],
    log:
        "results/logs/sweeps/{sweep}_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/sweep_figure.py"
