# The virtual promastigote itself (the study's Fig. 2).


rule virtual_promastigote_mesh:
    input:
        sources=script_sources("virtual_promastigote_mesh.py"),
    output:
        "results/meshes/virtual_promastigote.parquet",
    params:
        swimmer=config["swimmer"],
    log:
        "results/logs/virtual_promastigote_mesh.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/virtual_promastigote_mesh.py"


rule virtual_promastigote_figure:
    input:
        mesh=rules.virtual_promastigote_mesh.output[0],
        sources=script_sources("virtual_promastigote_figure.py"),
    output:
        report(
            "results/figures/virtual_promastigote.png",
            caption="../report/virtual_promastigote.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/virtual_promastigote_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/virtual_promastigote_figure.py"
