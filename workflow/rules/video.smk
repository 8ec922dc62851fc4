# From microscopy video to beat parameters (issue 5): synthetic populations with ground
# truth, synthesised and tracked in batches of cells, and the study's Fig. 1 and
# Fig. 4 (beat-parameter table, Fourier spectrum, model beat against the data).

# One synthesis and one tracking job per batch of cells (video_batches): rules made in a
# loop, since a job's outputs, one set per cell, cannot be a function of its wildcards.
for condition in config["video"]["conditions"]:
    for batch, cells in enumerate(video_batches(condition)):

        rule:
            name:
                f"synthesise_videos_{condition}_{batch:03d}"
            output:
                videos=[synthetic_video(condition, cell) for cell in cells],
                truths=[synthetic_video(condition, cell, "truth") for cell in cells],
            params:
                code=script_code("synthesise_video.py"),
                video=config["video"],
                condition=condition,
                cells=cells,
            log:
                f"results/logs/synthesise_video/{condition}_{batch:03d}.log",
            benchmark:
                f"results/benchmarks/synthesise_video/{condition}_{batch:03d}.tsv"
            conda:
                "../../envs/leishsim.yaml"
            script:
                "../scripts/synthesise_video.py"

        rule:
            name:
                f"track_videos_{condition}_{batch:03d}"
            input:
                videos=[synthetic_video(condition, cell) for cell in cells],
                truths=[synthetic_video(condition, cell, "truth") for cell in cells],
            output:
                **{name: [tracking_file(condition, cell, product) for cell in cells]
                   for name, product in TRACKING_PRODUCTS.items()},
            params:
                code=script_code("track_video.py"),
                condition=condition,
                names=cells,
            log:
                f"results/logs/track_video/{condition}_{batch:03d}.log",
            benchmark:
                f"results/benchmarks/track_video/{condition}_{batch:03d}.tsv"
            conda:
                "../../envs/leishsim.yaml"
            script:
                "../scripts/track_video.py"


rule track_user_video:
    input:
        videos=lambda wildcards: [USER_VIDEOS[wildcards.name]["path"]],
    output:
        **{name: [tracking_file("user", "{name}", product)] for name, product in TRACKING_PRODUCTS.items()},
    params:
        code=script_code("track_video.py"),
        video=lambda wildcards: USER_VIDEOS[wildcards.name],
        names=lambda wildcards: [wildcards.name],
    log:
        "results/logs/track_video/user_{name}.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/track_video.py"


rule user_videos_table:
    input:
        tracked=[tracking_file("user", name, "beat") for name in USER_VIDEOS],
    output:
        report(
            "results/tables/user_videos.csv",
            caption="../report/user_videos.rst",
            category=METHODS_VIDEO,
        ),
    params:
        code=script_code("user_videos_table.py"),
        videos=config["videos"],
    log:
        "results/logs/user_videos_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/user_videos_table.py"


rule beat_parameters_table:
    input:
        tracked=tracked("default"),
    output:
        csv=report(
            "results/tables/beat_parameters.csv",
            caption="../report/beat_parameters.rst",
            category=METHODS_VIDEO,
        ),
        tex="results/tables/beat_parameters.tex",
    params:
        code=script_code("beat_parameters_table.py"),
    log:
        "results/logs/beat_parameters_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/beat_parameters_table.py"


rule tracking_accuracy:
    input:
        tracked=[path for condition in config["video"]["conditions"] for path in tracked(condition)],
        truth=[path for condition in config["video"]["conditions"] for path in truths(condition)],
    output:
        report(
            "results/tables/tracking_accuracy.csv",
            caption="../report/tracking_accuracy.rst",
            category=METHODS_VIDEO,
        ),
    params:
        code=script_code("tracking_accuracy.py"),
    log:
        "results/logs/tracking_accuracy.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/tracking_accuracy.py"


rule fourier_spectrum_figure:
    input:
        spectrum=tracking_file("default", FIGURE_CELLS["sample"], "spectrum"),
        beat=tracking_file("default", FIGURE_CELLS["sample"], "beat"),
    output:
        report(
            "results/figures/fourier_spectrum.png",
            caption="../report/fourier_spectrum.rst",
            category=METHODS_VIDEO,
        ),
    params:
        code=script_code("fourier_spectrum_figure.py"),
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/fourier_spectrum_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/fourier_spectrum_figure.py"


rule model_beat_figure:
    input:
        waveform=tracking_file("default", FIGURE_CELLS["sample"], "waveform"),
        fits=tracking_file("default", FIGURE_CELLS["sample"], "fits"),
    output:
        report(
            "results/figures/model_beat_vs_data.png",
            caption="../report/model_beat.rst",
            category=METHODS_VIDEO,
        ),
    params:
        code=script_code("model_beat_figure.py"),
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/model_beat_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/model_beat_figure.py"


rule video_frames_figure:
    input:
        confined=[synthetic_video("default", cell) for cell in FIGURE_CELLS["confined"]],
    output:
        report(
            "results/figures/video_frames.png",
            caption="../report/video_frames.rst",
            category=METHODS_VIDEO,
        ),
    params:
        code=script_code("video_frames_figure.py"),
        video=config["video"],
        dpi=config["figures"]["dpi"],
    log:
        "results/logs/video_frames_figure.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/video_frames_figure.py"
