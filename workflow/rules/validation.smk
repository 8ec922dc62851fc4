# The boundary element solver against exact solutions (issue 3): a table of every
# case at the study's resolution, and the mesh convergence of the demanding ones.


rule solver_validation:
    input:
        sources=script_sources("solver_validation.py"),
    output:
        "results/validation/solver_cases.parquet",
    params:
        validation=config["validation"],
    threads: 2
    log:
        "results/logs/solver_validation.log",
    benchmark:
        "results/benchmarks/solver_validation.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_validation.py"


rule solver_convergence:
    input:
        sources=script_sources("solver_convergence.py"),
    output:
        "results/validation/solver_convergence.parquet",
    params:
        levels=config["validation"]["convergence_subdivisions"],
    threads: 2
    log:
        "results/logs/solver_convergence.log",
    benchmark:
        "results/benchmarks/solver_convergence.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_convergence.py"


rule solver_validation_table:
    input:
        cases=rules.solver_validation.output[0],
        sources=script_sources("solver_validation_table.py"),
    output:
        report(
            "results/tables/solver_validation.csv",
            caption="../report/solver_validation.rst",
            category=METHODS_SWIMMER,
        ),
    log:
        "results/logs/solver_validation_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_validation_table.py"


rule solver_convergence_figure:
    input:
        convergence=rules.solver_convergence.output[0],
        sources=script_sources("solver_convergence_figure.py"),
    output:
        report(
            "results/figures/solver_convergence.png",
            caption="../report/solver_convergence.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/solver_convergence_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_convergence_figure.py"
