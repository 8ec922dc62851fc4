# The reproduction note (issue 8): the values its text reads, then the PDF with latexmk.
# Without a TeX engine `all` leaves the PDF out (and says so); naming it fails with the
# packages to install.
import shutil
import sys

HAVE_TEX = shutil.which("latexmk") is not None and shutil.which("pdflatex") is not None
if not HAVE_TEX:
    print("leishsim: no latexmk/pdflatex, so `all` skips results/paper/ms.pdf "
          "(README.md: building the paper)", file=sys.stderr)

# The tables whose cells the manuscript reads, with the columns that name their rows (the
# solver's table lists the flagellum at each mesh of validation.tube_resolutions).
PAPER_TABLES = {
    "beat": ("results/tables/beat_parameters.csv", ["column"]),
    "tracking": ("results/tables/tracking_accuracy.csv", ["condition", "feature"]),
    "solver": ("results/tables/solver_validation.csv", ["case", "quantity", "elements"]),
    "drag": ("results/tables/drag_difference.csv", ["elements", "part", "h", "theta_over_pi", "body_length"]),
    "drag_comparison": ("results/tables/drag_difference_comparison.csv", ["elements", "part"]),
    "phase_planes": ("results/tables/phase_planes.csv", ["plane"]),
    "long_time": ("results/tables/long_time.csv", ["run"]),
    "sweep_ends": ("results/tables/sweep_ends.csv", ["sweep", "end"]),
    "step_check": ("results/tables/long_time_step_check.csv", ["production"]),
    "near_contact": ("results/tables/near_contact_convergence.csv", ["mode", "theta_over_pi", "roll_over_pi", "gap", "rate"]),
    "roll_rates": ("results/trajectories/beat_plane_roll_rates.parquet", ["run", "theta_over_pi", "h"]),
    "population": (rules.population_behaviour_table.output.summary, ["quantity"]),
}
PAPER_FIGURES = [
    rules.video_frames_figure.output[0],
    rules.fourier_spectrum_figure.output[0],
    rules.model_beat_figure.output[0],
    rules.virtual_promastigote_figure.output[0],
    rules.configuration_figure.output[0],
    rules.solver_convergence_figure.output[0],
    rules.beat_plane_alignment_figure.output[0],
    *phase_plane_figures(),
    rules.long_time_figure.output[0],
    rules.pusher_near_wall_figure.output[0],
    *expand(rules.sweep_figure.output[0], sweep=SWEEPS),
    rules.population_behaviour_figure.output[0],
]


rule paper_values:
    input:
        tables=[path for path, _ in PAPER_TABLES.values()],
        sources=script_sources("paper_values.py"),
    output:
        "results/paper/values.tex",
    params:
        names=list(PAPER_TABLES),
        row_keys=[keys for _, keys in PAPER_TABLES.values()],
        config={"swimmer": config["swimmer"], "beat": config["beat"], "population_runs": POPULATION_RUNS},
    log:
        "results/logs/paper_values.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/paper_values.py"


rule manuscript:
    input:
        tex="paper/ms.tex",
        bib="paper/refs.bib",
        values=rules.paper_values.output[0],
        figures=PAPER_FIGURES,
        tables=[
            rules.beat_parameters_table.output.tex,
            rules.drag_difference_table.output.tex,
            rules.long_time_summary.output.tex,
        ],
        sources=script_sources("manuscript.py"),
    output:
        "results/paper/ms.pdf",
    log:
        "results/logs/manuscript.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/manuscript.py"
