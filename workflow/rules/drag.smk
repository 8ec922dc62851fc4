# Table 1: the drag difference between the wall- and bulk-facing halves of the cell (issue 6).


rule drag_difference:
    input:
        sources=package_sources("stokes", "geometry", "swimmer", "analysis/drag.py"),
    output:
        "results/drag/drag_difference.parquet",
    params:
        swimmer=config["swimmer"],
        table=config["drag_difference"],
    threads: 2
    log:
        "results/logs/drag_difference.log",
    benchmark:
        "results/benchmarks/drag_difference.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/drag_difference.py"


rule drag_difference_table:
    input:
        rules.drag_difference.output[0],
        sources=package_sources("analysis/drag.py"),
    output:
        csv=report(
            "results/tables/drag_difference.csv",
            caption="../report/drag_difference.rst",
            category=RESULTS_ALIGNMENT,
        ),
        comparison=report(
            "results/tables/drag_difference_comparison.csv",
            caption="../report/drag_difference_comparison.rst",
            category=RESULTS_ALIGNMENT,
        ),
        tex="results/tables/drag_difference.tex",
    log:
        "results/logs/drag_difference_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/drag_difference_table.py"
