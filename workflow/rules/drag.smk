# Table 1: the drag difference between the wall- and bulk-facing halves of the cell (issue 6).


rule drag_difference:
    output:
        "results/drag/drag_difference.parquet",
    params:
        code=script_code("drag_difference.py"),
        swimmer=config["swimmer"],
        table=config["drag_difference"],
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
        drag=rules.drag_difference.output[0],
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
    params:
        code=script_code("drag_difference_table.py"),
    log:
        "results/logs/drag_difference_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/drag_difference_table.py"


# The study's Figs. 3 and 5: the configuration (h, θ), and the two halves' axial drag there.
rule drag_illustration:
    output:
        "results/drag/cumulative_axial_drag.parquet",
    params:
        code=script_code("drag_illustration.py"),
        swimmer=config["swimmer"],
        configuration=config["figures"]["configuration"],
    log:
        "results/logs/drag_illustration.log",
    benchmark:
        "results/benchmarks/drag_illustration.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/drag_illustration.py"


rule configuration_figure:
    input:
        drag=rules.drag_illustration.output[0],
        mesh=rules.virtual_promastigote_mesh.output[0],
    output:
        report(
            "results/figures/configuration_and_drag.pdf",
            caption="../report/configuration_and_drag.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        code=script_code("configuration_figure.py"),
    log:
        "results/logs/configuration_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/configuration_figure.py"
