# The virtual promastigote itself (the study's Fig. 2).


rule virtual_promastigote_mesh:
    output:
        "results/meshes/virtual_promastigote.parquet",
    params:
        code=script_code("virtual_promastigote_mesh.py"),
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
    output:
        report(
            "results/figures/virtual_promastigote.png",
            caption="../report/virtual_promastigote.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        code=script_code("virtual_promastigote_figure.py"),
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/virtual_promastigote_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/virtual_promastigote_figure.py"
