# The boundary element solver against exact solutions (issue 3): a table of every
# case at the study's resolution, and the mesh convergence of the demanding ones.


rule solver_validation:
    output:
        "results/validation/solver_cases.parquet",
    params:
        code=script_code("solver_validation.py"),
        validation=config["validation"],
    log:
        "results/logs/solver_validation.log",
    benchmark:
        "results/benchmarks/solver_validation.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_validation.py"


rule solver_convergence:
    output:
        "results/validation/solver_convergence.parquet",
    params:
        code=script_code("solver_convergence.py"),
        levels=config["validation"]["convergence_subdivisions"],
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
    output:
        report(
            "results/tables/solver_validation.csv",
            caption="../report/solver_validation.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        code=script_code("solver_validation_table.py"),
    log:
        "results/logs/solver_validation_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_validation_table.py"


rule solver_convergence_figure:
    input:
        convergence=rules.solver_convergence.output[0],
    output:
        report(
            "results/figures/solver_convergence.png",
            caption="../report/solver_convergence.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        code=script_code("solver_convergence_figure.py"),
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/solver_convergence_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/solver_convergence_figure.py"


# Near-contact accuracy (issue 17): the beat-averaged (ḣ, θ̇, ψ̇) just above the contact height
# under refinement of the flagellum mesh and the near-wall quadrature, one job per configuration.
NEAR_CONTACT = config["validation"]["near_contact"]
try:  # the settings the assembly takes, refused here rather than in the study's jobs
    quadrature_arrays(NEAR_CONTACT["refined_quadrature"])
except ValueError as error:
    raise ValueError(config_value_message("validation.near_contact.refined_quadrature",
                                          NEAR_CONTACT["refined_quadrature"], str(error),
                                          f"changes to {DEFAULT_QUADRATURE}")) from None


wildcard_constraints:
    configuration=r"\d{3}",


rule near_contact_configuration:
    output:
        "results/validation/near_contact/{configuration}.parquet",
    params:
        code=script_code("near_contact_configuration.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        configuration=lambda wildcards: NEAR_CONTACT["configurations"][int(wildcards.configuration)],
        flagellum_meshes=NEAR_CONTACT["flagellum_meshes"],
        refined_quadrature=NEAR_CONTACT["refined_quadrature"],
        n_phases=NEAR_CONTACT["n_phases"],
        refine_below_gap=NEAR_CONTACT["refine_below_gap"],
    log:
        "results/logs/validation/near_contact_{configuration}.log",
    benchmark:
        "results/benchmarks/validation/near_contact_{configuration}.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/near_contact_configuration.py"


rule near_contact_table:
    input:
        configurations=expand(
            rules.near_contact_configuration.output[0],
            configuration=[f"{k:03d}" for k in range(len(NEAR_CONTACT["configurations"]))],
        ),
    output:
        report(
            "results/tables/near_contact_convergence.csv",
            caption="../report/near_contact_convergence.rst",
            category=METHODS_SWIMMER,
        ),
    params:
        code=script_code("near_contact_table.py"),
        tolerance=NEAR_CONTACT["tolerance"],
    log:
        "results/logs/validation/near_contact_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/near_contact_table.py"
