# Each tracked cell simulated as itself (issue 18): one job per cell of the sample (the first
# population_runs.cells of the default condition and every user video), each its own virtual
# promastigote making the same approach to the wall; then the population's table and figure.


wildcard_constraints:
    source="default|user",


rule population_cell:
    input:
        beat=tracking_file("{source}", "{cell}", "beat"),
    output:
        row="results/population/{source}/{cell}.parquet",
        trajectory="results/trajectories/population/{source}/{cell}.parquet",
    params:
        code=script_code("population_cell.py"),
        approach=POPULATION_RUNS["approach"],
        mesh=POPULATION_RUNS["mesh"],
        swimmer=config["swimmer"],
        checkpoint="results/checkpoints/population/{source}/{cell}.parquet",
        checkpoint_beats=config["long_time"]["checkpoint_beats"],
    log:
        "results/logs/population/{source}/{cell}.log",
    benchmark:
        "results/benchmarks/population/{source}/{cell}.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/population_cell.py"


rule population_behaviour_table:
    input:
        rows=[f"results/population/{source}/{cell}.parquet" for source, cell in population_sample()],
    output:
        table=report(
            "results/tables/population_behaviour.csv",
            caption="../report/population_behaviour.rst",
            category=RESULTS_POPULATION,
        ),
        summary="results/tables/population_summary.csv",
    params:
        code=script_code("population_behaviour_table.py"),
    log:
        "results/logs/population/population_behaviour_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/population_behaviour_table.py"


rule population_behaviour_figure:
    input:
        table=rules.population_behaviour_table.output.table,
        summary=rules.population_behaviour_table.output.summary,
    output:
        report(
            "results/figures/population_behaviour.pdf",
            caption="../report/population_behaviour_figure.rst",
            category=RESULTS_POPULATION,
        ),
    params:
        code=script_code("population_behaviour_figure.py"),
    log:
        "results/logs/population/population_behaviour_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/population_behaviour_figure.py"
