# leishsim: every figure and table of Walker et al. (2019), boundary behaviours of
# Leishmania mexicana, rebuilt from configuration. This file is the table of contents;
# the rules live in workflow/rules/, one file per figure/table family.
import sys
from pathlib import Path

import yaml

from jsonschema import ValidationError
from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version, validate

min_version("9.0")

# The checkout's own package, also at parse time (config messages, rule sources).
sys.path.insert(0, f"{workflow.basedir}/workflow")
from leishsim.config_errors import config_error_message, unemptied_mappings
from leishsim.runtime import failure_reasons
from leishsim.scheduler_timers import keep_one_reevaluation_timer
from snakemake.scheduling.job_scheduler import JobScheduler

# Snakemake 9.27's scheduler starts a timer a pass, and its chains multiply with the jobs
# done until its own process takes a quarter of a core: one pending timer at a time.
keep_one_reevaluation_timer(JobScheduler)


configfile: "config/config.yaml"


try:
    validate(config, "workflow/schemas/config.schema.yaml")
except WorkflowError as error:
    if not isinstance(error.__context__, ValidationError):
        raise
    raise WorkflowError(f"invalid config\n{config_error_message(error.__context__)}") from None

# Config files merge key by key, so an empty mapping in a user's file that the merge fills
# would change nothing while it reads as if it emptied the section: refused, not merged.
for _file in workflow.overwrite_configfiles:
    _empty = unemptied_mappings(yaml.safe_load(Path(_file).read_text()), config)
    if _empty:
        raise WorkflowError(
            f"invalid config file {_file}: {', '.join(_empty)} set to {{}}\n"
            "config files merge key by key into config/config.yaml, so an empty mapping removes nothing; "
            "to build a part only, name its output file as the target (README, Running)")


report: "workflow/report/workflow.rst"


# Every job takes one thread: on the two cores the paper run is timed on, two jobs of one
# thread do more work than one job of two (README, Performance). Where cores would idle,
# --set-threads RULE=N gives a rule's jobs more.
include: "workflow/rules/common.smk"
include: "workflow/rules/swimmer.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/drag.smk"
include: "workflow/rules/phase_plane.smk"
include: "workflow/rules/trajectories.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/video.smk"
include: "workflow/rules/population.smk"
include: "workflow/rules/paper.smk"


rule all:
    input:
        rules.virtual_promastigote_figure.output,
        rules.solver_validation_table.output,
        rules.solver_convergence_figure.output,
        rules.near_contact_table.output,
        rules.free_swimming_movie.output,
        rules.drag_difference_table.output,
        rules.configuration_figure.output,
        expand(rules.phase_plane_figure.output, plane=PHASE_PLANES),
        rules.phase_plane_summary.output,
        rules.long_time_figure.output,
        rules.beat_plane_alignment_figure.output,
        rules.pusher_near_wall_figure.output,
        rules.long_time_summary.output,
        expand(rules.long_time_movie.output, run=config["long_time"]["movies"]),
        expand(rules.sweep_figure.output, sweep=SWEEPS),
        rules.video_frames_figure.output,
        rules.beat_parameters_table.output,
        rules.fourier_spectrum_figure.output,
        rules.model_beat_figure.output,
        rules.tracking_accuracy.output,
        rules.user_videos_table.output if config["videos"] else [],
        rules.population_behaviour_table.output,
        rules.population_behaviour_figure.output,
        rules.findings_table.output,
        rules.paper_values.output,
        rules.manuscript.output if HAVE_TEX else [],
    default_target: True


# Snakemake reports each failed job in a block that ends with the name of its log; the
# reason is in the log. Printed here, after the blocks, it is what the user reads last.
onerror:
    reasons = failure_reasons(log)
    if reasons:
        print("\nWhy the run failed (each job's log holds its traceback):", *reasons, sep="\n  ", file=sys.stderr)
