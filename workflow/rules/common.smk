# Shared by every rules file: the job environment and the identity of the package sources
# that each rule's script runs, so that editing a module reruns exactly what depends on it.
import os
import re
from functools import lru_cache
from pathlib import Path

from leishsim.analysis.phase_plane import FIELD_KEYS, grid_problem, plane_swimmer, theta_chunks, time_reversal_sources
from leishsim.analysis.run_spec import RunSpec, prefix_sources, shared_approach_groups, step_check_runs
from leishsim.analysis.runs import approach_stop_gap, run_swimmer, start_clearance, start_problem
from leishsim.config_errors import config_value_message
from leishsim.import_closure import closure_sha256
from leishsim.io import run_table_path
from leishsim.stokes.assembly import DEFAULT_QUADRATURE, quadrature_arrays

REPOSITORY = Path(workflow.basedir)
PACKAGE = REPOSITORY / "workflow" / "leishsim"

# Jobs import the package of this checkout, also when run in a conda environment
# or from a copy of the workflow; Numba keeps its cache out of the source tree.
# These are set here, not required of the user, hence no envvars directive. The conda
# environment does not install the package (pip -e .): Snakemake keys environments on
# the file's content, so every checkout and copy would share one, and import the code of
# whichever created it.
os.environ.update(
    PYTHONPATH=os.pathsep.join(
        p for p in (str(REPOSITORY / "workflow"), os.environ.get("PYTHONPATH")) if p
    )
)
os.environ.setdefault("NUMBA_CACHE_DIR", str(REPOSITORY / ".cache" / "numba"))


@lru_cache(maxsize=None)  # the video batches' rules ask for the same scripts' code dozens of times
def script_code(script):
    """{package file that the rule's script (a file of workflow/scripts/) imports, directly or
    through other package modules, relative to the repository: its SHA-256}, computed from
    the source text when the workflow is parsed, never kept by hand. A parameter rather
    than inputs: Snakemake reruns a job whose parameters changed, and a pass of its scheduler
    looks up every input of every job ready to run, which with some thirty sources a job
    took a quarter of a core through the paper run."""
    return closure_sha256(REPOSITORY / "workflow" / "scripts" / script, PACKAGE, REPOSITORY)


# Report categories (snakemake --report): the study's sections, in its order.
METHODS_VIDEO = "1. Methods: videomicroscopy and flagellar kinematics (Figs. 1, 4)"
METHODS_SWIMMER = "2. Methods: the virtual promastigote and the numerical scheme (Figs. 2, 3, 5)"
RESULTS_ALIGNMENT = "3. Results: beat-plane alignment and tip-first contact (§3.2-3.3, Table 1)"
RESULTS_NO_FORCE = "4. Results: swimming without a surface force (§3.4, Figs. 6, 7)"
RESULTS_FORCE = "5. Results: repulsive surface forces (§3.5, Fig. 8, Movies 2-5)"
APPENDIX_MORPHOLOGY = "6. Appendix C: effects of body morphology (Fig. C.1)"
RESULTS_POPULATION = "7. Beyond the study: each tracked cell simulated as itself"
COMPARISON = "8. Comparison with the study: the findings F1-F6"

# The video products (video.smk): the synthetic population's cells per imaging condition,
# and the users' own videos from the config.
USER_VIDEOS = {video["name"]: video for video in config["videos"]}
if len(USER_VIDEOS) < len(config["videos"]):
    _names = [video["name"] for video in config["videos"]]
    _twice = sorted({name for name in _names if _names.count(name) > 1})
    raise ValueError(config_value_message("videos[].name", _twice, "given to more than one video, whose outputs "
                                          "would overwrite each other", "a name of its own for each video"))
CONDITION_PATTERN = "|".join(config["video"]["conditions"])
POPULATION_RUNS = config["population_runs"]


def synthetic_video(condition, cell, product="video"):
    """A synthetic video (product "video", .avi) or its ground truth ("truth", parquet)."""
    return f"results/videos/{condition}/{cell}" + (".avi" if product == "video" else f"_{product}.parquet")


def tracking_file(source, cell, product):
    """A tracked cell's table: ``product`` beat, waveform, spectrum or fits; ``source`` an
    imaging condition or "user" (wildcards in braces give the rules' patterns)."""
    return f"results/tracking/{source}/{cell}_{product}.parquet"


TRACKING_PRODUCTS = {"beats": "beat", "waveforms": "waveform", "spectra": "spectrum", "fits": "fits"}


def population(condition):
    video = config["video"]
    size = video["population"] if condition == "default" else video["degraded_population"]
    return [f"cell_{k:03d}" for k in range(size)]


FIGURE_CELLS = config["video"]["figure_cells"]
_outside = sorted({*FIGURE_CELLS["confined"], FIGURE_CELLS["bulk"], FIGURE_CELLS["sample"]} - set(population("default")))
if _outside:
    raise ValueError(f"config video.figure_cells names {_outside}, not among the video.population = "
                     f"{config['video']['population']} default-condition cells")


def video_batches(condition):
    """The population's cells in the batches that one synthesis or tracking job takes
    (config video: cells_per_job): a video takes seconds, about as long as a job's
    start-up, so single-video jobs would spend half their time starting."""
    cells = population(condition)
    size = config["video"]["cells_per_job"]
    return [cells[first:first + size] for first in range(0, len(cells), size)]


def population_sample():
    """(source, cell) of every cell simulated as itself (population.smk): the first
    population_runs.cells of the default condition ("default"), then the user videos ("user")."""
    cells = POPULATION_RUNS["cells"]
    if cells > config["video"]["population"]:
        raise ValueError(f"population_runs.cells = {cells} exceeds video.population = {config['video']['population']}")
    return [("default", cell) for cell in population("default")[:cells]] + [("user", name) for name in USER_VIDEOS]


def tracked(condition):
    return [tracking_file(condition, cell, "beat") for cell in population(condition)]


def truths(condition):
    return [synthetic_video(condition, cell, "truth") for cell in population(condition)]


# The phase planes (phase_plane.smk): a pusher plane with a puller twin (the same body and
# grids) is that plane time-reversed, derived rather than computed; every other plane is
# computed in chunk jobs of phase_planes.thetas_per_job angles.
PHASE_PLANES = config["phase_planes"]["planes"]
PLANE_PATTERN = "|".join(PHASE_PLANES)
for _plane, _settings in PHASE_PLANES.items():
    _problem = grid_problem(plane_swimmer(config["swimmer"], config["beat"], _settings), _settings,
                            n_phases=config["phase_planes"]["n_phases"], contact_gap=config["phase_planes"]["contact_gap"])
    if _problem:
        _key, *_why = _problem
        raise ValueError(config_value_message(f"phase_planes.planes.{_plane}.{_key}", _settings[_key], *_why))
REVERSED_PLANES = time_reversal_sources(PHASE_PLANES)
COMPUTED_PLANE_PATTERN = "|".join(plane for plane in PHASE_PLANES if plane not in REVERSED_PLANES)
REVERSED_PLANE_PATTERN = "|".join(REVERSED_PLANES) or "(?!)"


def plane_chunks(plane):
    """The θ-grid indices of each of a computed plane's chunk jobs."""
    return theta_chunks(PHASE_PLANES[plane]["theta_over_pi"]["points"], config["phase_planes"]["thetas_per_job"])


def phase_plane_chunks(wildcards):
    chunks = range(len(plane_chunks(wildcards.plane)))
    return expand(rules.phase_plane_chunk.output[0], plane=wildcards.plane, chunk=[f"{k:03d}" for k in chunks])


def plane_grid(plane):
    """The keys of a plane that its field depends on (not its title or trajectory starts)."""
    return {key: PHASE_PLANES[plane][key] for key in FIELD_KEYS}


# Long-time runs and sweeps (trajectories.smk, sweeps.smk): one job per run and per sweep
# value, each a RunSpec checked here, when the config is read.
STEPS_PER_BEAT = config["long_time"]["steps_per_beat"]
LONG_TIME_RUNS = {
    name: RunSpec.from_config(entry, steps_per_beat=STEPS_PER_BEAT, name=name)
    for name, entry in config["long_time"]["runs"].items()
}
RUN_PATTERN = "|".join(LONG_TIME_RUNS)
# the lists of run names elsewhere in long_time, each checked against long_time.runs
_RUN_LISTS = {key: config["long_time"][key] for key in ("trajectory_figure", "pusher_figure", "alignment_figure",
                                                          "movies")}
_RUN_LISTS["alignment_rates.runs"] = config["long_time"]["alignment_rates"]["runs"]
for _key, _names in _RUN_LISTS.items():
    _unknown = [name for name in _names if name not in LONG_TIME_RUNS]
    if _unknown:
        raise ValueError(config_value_message(f"long_time.{_key}", _unknown,
                                              "names runs that long_time.runs does not define", "names of long_time.runs"))
SWEEPS = config["sweeps"]
SWEEP_PATTERN = "|".join(SWEEPS) or "(?!)"
SWEEP_RUNS = {
    sweep: [
        RunSpec.from_config(settings["run"], steps_per_beat=STEPS_PER_BEAT, name=f"sweeps.{sweep}.run").with_values(
            **{settings["parameter"]: value}
        )
        for value in settings["values"]
    ]
    for sweep, settings in SWEEPS.items()
}


def check_start(key, spec):
    """Refuse a run (config key ``key``) whose start :func:`leishsim.analysis.runs.start_problem` refuses."""
    problem = start_problem(run_swimmer(config["swimmer"], config["beat"], spec), spec)
    if problem:
        start = {"theta_over_pi": spec.theta_over_pi, "h": spec.h, "roll_over_pi": spec.roll_over_pi}
        raise ValueError(config_value_message(key, start, *problem))


for _name, _spec in LONG_TIME_RUNS.items():
    check_start(f"long_time.runs.{_name}", _spec)
for _sweep, _specs in SWEEP_RUNS.items():
    for _value, _spec in zip(SWEEPS[_sweep]["values"], _specs):
        check_start(f"sweeps.{_sweep}.run (with {SWEEPS[_sweep]['parameter']} = {_value:g})", _spec)

ALIGNMENT_RATES = config["long_time"]["alignment_rates"]
# the step-convergence controls: each a run at the production step and the same run at a smaller one
STEP_CHECKS = config["long_time"]["step_check"]
for check in STEP_CHECKS:
    step_check_runs(LONG_TIME_RUNS, **check)


def sweep_member_names(sweep):
    """The run names of a sweep's values, "<sweep>/<member>" (see run_table_path)."""
    return [f"{sweep}/{k:03d}" for k in range(len(SWEEP_RUNS[sweep]))]


def sweep_members(sweep):
    return [run_table_path(name) for name in sweep_member_names(sweep)]


# Every run simulated or cut, by the name its table has (run_table_path); one that is the
# first part of another is cut from it (rule run_prefix, trajectories.smk)
RUN_SPECS = {
    **LONG_TIME_RUNS,
    **{name: spec for sweep, specs in SWEEP_RUNS.items() for name, spec in zip(sweep_member_names(sweep), specs)},
}
PREFIX_SOURCES = prefix_sources(RUN_SPECS, config["swimmer"])
PREFIX_PATTERN = "|".join(re.escape(name) for name in PREFIX_SOURCES) or "(?!)"
# Runs that differ in their wall force alone share their approach to the wall, until the
# swimmer first comes within the force's reach (rule shared_approach); a group whose start
# is within the reach in its first beat has none, as it would part at once
SHARED_APPROACHES = {}
for _name, (_spec, _members) in shared_approach_groups(
        {name: spec for name, spec in RUN_SPECS.items() if name not in PREFIX_SOURCES}, config["swimmer"]).items():
    _stop_gap = approach_stop_gap([RUN_SPECS[member] for member in _members])
    if start_clearance(run_swimmer(config["swimmer"], config["beat"], _spec), _spec)[1] >= _stop_gap:
        SHARED_APPROACHES[_name] = {"spec": _spec, "stop_gap": _stop_gap, "members": _members}
APPROACH_OF = {member: name for name, approach in SHARED_APPROACHES.items() for member in approach["members"]}
APPROACH_PATTERN = "|".join(re.escape(name) for name in SHARED_APPROACHES) or "(?!)"


def shared_approach_table(name):
    """The table of the approach the run ``name`` goes on from, or none ([])."""
    return f"results/approaches/{APPROACH_OF[name]}.parquet" if name in APPROACH_OF else []


def prefix_source(wildcards):
    """The table a cut run is cut from; its own path must be the one its name gives."""
    if run_table_path(wildcards.prefix) != f"results/{wildcards.folder}/{wildcards.prefix}.parquet":
        raise ValueError(f"run {wildcards.prefix!r} has no table in results/{wildcards.folder}/")
    return run_table_path(PREFIX_SOURCES[wildcards.prefix])


def long_time_specs(names):
    """{name: run spec} of the named runs (names checked against long_time.runs above)."""
    return {name: LONG_TIME_RUNS[name] for name in names}


def long_time_runs(names):
    """The trajectory files of the named runs."""
    return [run_table_path(name) for name in long_time_specs(names)]
