# The reproduction note (issue 8): the values its text reads, then the PDF with latexmk.
# Without a TeX engine `all` leaves the PDF out (and says so); naming it fails with the
# packages to install.
import shutil
import sys

HAVE_TEX = shutil.which("latexmk") is not None and shutil.which("pdflatex") is not None
if not HAVE_TEX:
    print("leishsim: no latexmk/pdflatex, so `all` skips results/paper/ms.pdf "
          "(README.md: building the paper)", file=sys.stderr)

# The study's findings F1-F6 against ours, one verdict each, from the tables below
rule findings_table:
    input:
        phase_planes=rules.phase_plane_summary.output[0],
        long_time=rules.long_time_summary.output.csv,
        step_check=rules.long_time_summary.output.step_check,
        drag=rules.drag_difference_table.output.csv,
        drag_comparison=rules.drag_difference_table.output.comparison,
        sweep_ends=rules.long_time_summary.output.sweep_ends,
    output:
        csv=report(
            "results/tables/findings.csv",
            caption="../report/findings.rst",
            category=COMPARISON,
        ),
        tex="results/tables/findings.tex",
    params:
        code=script_code("findings_table.py"),
        alignment_runs=ALIGNMENT_RATES["runs"],
    log:
        "results/logs/findings_table.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/findings_table.py"


# The tables whose cells the manuscript reads, with the columns that name their rows (the
# solver's table lists the flagellum at each mesh of validation.tube_resolutions).
PAPER_TABLES = {
    "beat": (rules.beat_parameters_table.output.csv, ["column"]),
    "tracking": (rules.tracking_accuracy.output[0], ["condition", "feature"]),
    "solver": (rules.solver_validation_table.output[0], ["case", "quantity", "elements"]),
    "drag": (rules.drag_difference_table.output.csv, ["elements", "part", "h", "theta_over_pi", "body_length"]),
    "drag_comparison": (rules.drag_difference_table.output.comparison, ["elements", "part"]),
    "phase_planes": (rules.phase_plane_summary.output[0], ["plane"]),
    "long_time": (rules.long_time_summary.output.csv, ["run"]),
    "sweep_ends": (rules.long_time_summary.output.sweep_ends, ["sweep", "end"]),
    "step_check": (rules.long_time_summary.output.step_check, ["production"]),
    "near_contact": (rules.near_contact_table.output[0], ["mode", "theta_over_pi", "roll_over_pi", "gap", "rate"]),
    "roll_rates": (rules.beat_plane_roll_rates.output[0], ["run", "theta_over_pi", "h"]),
    "population": (rules.population_behaviour_table.output.summary, ["quantity"]),
    "findings": (rules.findings_table.output.csv, ["finding"]),
}
PAPER_FIGURES = [
    rules.video_frames_figure.output[0],
    rules.fourier_spectrum_figure.output[0],
    rules.model_beat_figure.output[0],
    rules.virtual_promastigote_figure.output[0],
    rules.configuration_figure.output[0],
    rules.solver_convergence_figure.output[0],
    rules.beat_plane_alignment_figure.output[0],
    *expand(rules.phase_plane_figure.output[0], plane=PHASE_PLANES),
    rules.long_time_figure.output[0],
    rules.pusher_near_wall_figure.output[0],
    *expand(rules.sweep_figure.output[0], sweep=SWEEPS),
    rules.population_behaviour_figure.output[0],
]


rule paper_values:
    input:
        tables=[path for path, _ in PAPER_TABLES.values()],
    output:
        "results/paper/values.tex",
    params:
        code=script_code("paper_values.py"),
        names=list(PAPER_TABLES),
        row_keys=[keys for _, keys in PAPER_TABLES.values()],
        config={"swimmer": config["swimmer"], "beat": config["beat"], "population_runs": POPULATION_RUNS,
                "validation": {"near_contact": config["validation"]["near_contact"]}},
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
            rules.findings_table.output.tex,
        ],
    output:
        "results/paper/ms.pdf",
    params:
        code=script_code("manuscript.py"),
    log:
        "results/logs/manuscript.log",
    conda:
        "../../envs/leishsim.yaml"
    script:
        "../scripts/manuscript.py"
