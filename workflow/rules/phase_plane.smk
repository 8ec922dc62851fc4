# Beat-averaged phase planes of the puller and the pusher, full-size and reduced body
# (issue 6: Figs. 6 and 7, §3.4). Each computed plane's grid is split into chunk jobs of
# phase_planes.thetas_per_job angles, so that --cores N or a cluster executor spreads the
# work; a rule merges the chunks. A pusher plane with a puller twin is derived from it.


wildcard_constraints:
    plane=PLANE_PATTERN,
    chunk=r"\d{3}",


rule phase_plane_chunk:
    output:
        "results/phase_planes/{plane}/chunk_{chunk}.parquet",
    wildcard_constraints:
        plane=COMPUTED_PLANE_PATTERN,
    params:
        code=script_code("phase_plane_chunk.py"),
        swimmer=config["swimmer"],
        beat=config["beat"],
        plane=lambda wildcards: plane_grid(wildcards.plane),
        theta_indices=lambda wildcards: plane_chunks(wildcards.plane)[int(wildcards.chunk)],
        n_phases=config["phase_planes"]["n_phases"],
        contact_gap=config["phase_planes"]["contact_gap"],
    log:
        "results/logs/phase_planes/{plane}/chunk_{chunk}.log",
    benchmark:
        "results/benchmarks/phase_planes/{plane}/chunk_{chunk}.tsv"
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/phase_plane_chunk.py"


rule phase_plane_field:
    input:
        chunks=phase_plane_chunks,
    output:
        "results/phase_planes/{plane}.parquet",
    wildcard_constraints:
        plane=COMPUTED_PLANE_PATTERN,
    params:
        code=script_code("phase_plane_field.py"),
    log:
        "results/logs/phase_planes/{plane}.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/phase_plane_field.py"


rule phase_plane_time_reversed:
    input:
        source=lambda wildcards: rules.phase_plane_field.output[0].format(plane=REVERSED_PLANES[wildcards.plane]),
    output:
        "results/phase_planes/{plane}.parquet",
    wildcard_constraints:
        plane=REVERSED_PLANE_PATTERN,
    params:
        code=script_code("phase_plane_time_reversed.py"),
        plane=lambda wildcards: plane_grid(wildcards.plane),
        source=lambda wildcards: REVERSED_PLANES[wildcards.plane],
    log:
        "results/logs/phase_planes/{plane}.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/phase_plane_time_reversed.py"


rule phase_portrait:
    input:
        field=rules.phase_plane_field.output[0],
    output:
        trajectories="results/phase_planes/{plane}_trajectories.parquet",
        fixed_points="results/phase_planes/{plane}_fixed_points.parquet",
    params:
        code=script_code("phase_portrait.py"),
        starts=lambda wildcards: PHASE_PLANES[wildcards.plane]["starts"],
        duration=config["phase_planes"]["trajectory_duration"],
        step=config["phase_planes"]["trajectory_step"],
    log:
        "results/logs/phase_planes/{plane}_portrait.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/phase_portrait.py"


rule phase_plane_figure:
    input:
        field=rules.phase_plane_field.output[0],
        trajectories=rules.phase_portrait.output.trajectories,
        fixed_points=rules.phase_portrait.output.fixed_points,
    output:
        report(
            "results/figures/phase_plane_{plane}.pdf",
            caption="../report/phase_plane.rst",
            category=RESULTS_NO_FORCE,
            labels={"plane": "{plane}"},
        ),
    params:
        code=script_code("phase_plane_figure.py"),
        title=lambda wildcards: PHASE_PLANES[wildcards.plane]["title"],
    log:
        "results/logs/phase_planes/{plane}_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/phase_plane_figure.py"


rule phase_plane_summary:
    input:
        fields=expand(rules.phase_plane_field.output[0], plane=PHASE_PLANES),
        trajectories=expand(rules.phase_portrait.output.trajectories, plane=PHASE_PLANES),
        fixed_points=expand(rules.phase_portrait.output.fixed_points, plane=PHASE_PLANES),
    output:
        report(
            "results/tables/phase_planes.csv",
            caption="../report/phase_planes.rst",
            category=RESULTS_NO_FORCE,
        ),
    params:
        code=script_code("phase_plane_summary.py"),
        planes=list(PHASE_PLANES),
    log:
        "results/logs/phase_planes/summary.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/phase_plane_summary.py"
