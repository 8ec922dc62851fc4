"""The run spec of a long-time simulation or sweep value: what to simulate, checked once.

A run spec (:class:`RunSpec`; config ``long_time: runs:`` and ``sweeps: <sweep>: run:``,
schema ``$defs/run``) names the beat ``mode``, the start (θ/π, h, roll ψ/π) in the
configuration of :mod:`leishsim.swimmer.frames`, the beat phase at the start, the duration
in ``beats``, the strength ``wall_force`` of the repulsive force (0: none), the largest
step as a fraction of the period, and optional body changes. The workflow builds it when
it reads the config (so a bad run fails before any job starts) and passes the complete
dict of :meth:`RunSpec.as_config` to the job and into the provenance of its trajectory,
so that no reader applies a default of its own. This module imports nothing heavy: the
Snakefile loads it. Simulating a spec: :mod:`leishsim.analysis.runs`.
"""

import math
from dataclasses import MISSING, asdict, dataclass, fields

#: the ranges of the start's angles over π: θ from the direction into the wall, [0, π], and
#: the roll ψ about the cell axis, [−π, π] (a value beyond would name the same start twice)
ANGLE_RANGES = {"theta_over_pi": (0.0, 1.0), "roll_over_pi": (-1.0, 1.0)}

#: the optional body changes of a run, applied in this order (:func:`run_swimmer`)
BODY_CHANGES = ("body_length", "aspect_ratio", "body_volume_factor")


@dataclass(frozen=True)
class RunSpec:
    """One long-time run near the wall.

    mode : "puller" or "pusher"
    theta_over_pi, h : the start, θ/π of the cell axis from the direction into the wall and
        the height of the flagellar base (10 µm)
    beats : duration in beat periods
    wall_force : strength g of the repulsive force (0: none, and the run stops at contact)
    steps_per_beat : the largest Heun step is T/steps_per_beat (it shrinks near the wall)
    roll_over_pi : the start's roll ψ/π of the beat plane about the cell axis (0: the beat
        plane contains the wall normal)
    start_phase : fraction of the beat cycle at the start, in [0, 1); 0.5 starts the
        stroke half a period on
    body_length, aspect_ratio, body_volume_factor : body changes (None: the swimmer's body)
    """

    mode: str
    theta_over_pi: float
    h: float
    beats: float
    wall_force: float
    steps_per_beat: int
    roll_over_pi: float = 0.0
    start_phase: float = 0.0
    body_length: float | None = None
    aspect_ratio: float | None = None
    body_volume_factor: float | None = None

    def __post_init__(self):
        problems = []
        if self.mode not in ("puller", "pusher"):
            problems.append(f"mode must be 'puller' or 'pusher', got {self.mode!r}")
        for name, (low, high) in ANGLE_RANGES.items():
            if not low <= getattr(self, name) <= high:
                problems.append(f"{name} must be in [{low:g}, {high:g}], got {getattr(self, name)!r}")
        for name in ("h", "beats", *BODY_CHANGES):
            value = getattr(self, name)
            if value is not None and not value > 0:
                problems.append(f"{name} must be positive, got {value!r}")
        if not self.wall_force >= 0:
            problems.append(f"wall_force must be ≥ 0, got {self.wall_force!r}")
        if not (isinstance(self.steps_per_beat, int) and self.steps_per_beat >= 2):
            problems.append(f"steps_per_beat must be an integer ≥ 2, got {self.steps_per_beat!r}")
        if not 0.0 <= self.start_phase < 1.0:
            problems.append(f"start_phase must be in [0, 1), got {self.start_phase!r}")
        if problems:
            raise ValueError("; ".join(problems))

    @classmethod
    def from_config(cls, entry, *, steps_per_beat=None, name="run"):
        """From a config entry (dict); ``steps_per_beat`` is long_time.steps_per_beat, used where
        the entry has none. A key the spec lacks, or a missing one, is a ValueError naming it."""
        known = {field.name for field in fields(cls)}
        unknown = sorted(set(entry) - known)
        if unknown:
            raise ValueError(f"run {name!r}: unknown keys {unknown}; a run takes {sorted(known)}")
        values = dict(entry)
        if "steps_per_beat" not in values and steps_per_beat is not None:
            values["steps_per_beat"] = steps_per_beat
        required = [field.name for field in fields(cls) if field.default is MISSING]
        missing = [key for key in required if key not in values]
        if missing:
            raise ValueError(f"run {name!r}: missing keys {missing}")
        try:
            return cls(**values)
        except ValueError as error:
            raise ValueError(f"run {name!r}: {error}") from None

    def as_config(self):
        """Every key, the unset body changes left out: :meth:`from_config` of it is this spec."""
        return {key: value for key, value in asdict(self).items() if value is not None}

    def with_values(self, **changes):
        """The same spec with some keys changed (a sweep's parameter), checked again."""
        return RunSpec.from_config({**self.as_config(), **changes})

    @property
    def theta(self):
        return math.pi * self.theta_over_pi

    @property
    def roll(self):
        return math.pi * self.roll_over_pi

    @property
    def wall_force_label(self):
        """"g = …" of the repulsive force, or "no force", for legends and titles."""
        return f"g = {self.wall_force:g}" if self.wall_force > 0 else "no force"


def step_check_runs(runs, *, production, refined, finest=None):
    """The specs of a step-convergence check, from {name: RunSpec}: (production, refined),
    or (production, refined, finest) with a third run at a step smaller still. Each must be
    the run before it but for ``steps_per_beat`` and ``beats`` (they are compared over the
    shortest), with more steps per beat."""
    names = [name for name in (production, refined, finest) if name is not None]
    missing = [name for name in names if name not in runs]
    if missing:
        raise ValueError(f"the step check names runs that long_time.runs lacks: {missing}")
    for coarser, finer in zip(names, names[1:]):
        coarse, fine = runs[coarser], runs[finer]
        if coarse.with_values(steps_per_beat=fine.steps_per_beat, beats=fine.beats) != fine or (
                fine.steps_per_beat <= coarse.steps_per_beat):
            raise ValueError(f"the step check's runs {coarser!r} and {finer!r} must differ in steps_per_beat "
                             f"and beats alone, {finer!r} with more steps per beat")
    return tuple(runs[name] for name in names)


#: a run is cut only from a run at most this many times as long, so that building it alone
#: (naming its file) costs at most that many times its own simulation
PREFIX_MAX_RATIO = 2.0


def run_identity(spec, swimmer, *, ignoring=()):
    """The settings of ``spec`` that make its trajectory, less the keys ``ignoring``, as a
    hashable key: runs of equal keys differ in those keys alone. A body change that changes
    nothing (``body_length`` equal to the ``swimmer`` config's, a ``body_volume_factor`` of
    1) counts as none: it scales the body by exactly 1."""
    config = spec.as_config()
    if config.get("body_length") == swimmer.get("body_length"):
        config.pop("body_length")
    if config.get("body_volume_factor") == 1.0:
        config.pop("body_volume_factor")
    for key in ignoring:
        config.pop(key)
    return tuple(sorted(config.items()))


def prefix_sources(runs, swimmer):
    """{name: source} for each run of ``runs`` ({name: RunSpec}) that is the first part of
    another, its source: the same swimmer, start, start phase, force and step, only fewer
    beats, and at most :data:`PREFIX_MAX_RATIO` times fewer.

    Such a run need not be simulated: the integrator's steps do not depend on the run's
    length, so its trajectory is the source's cut at its end
    (:func:`leishsim.analysis.runs.run_prefix`), to the bit. That holds when the run ends
    on the grid of the largest step (beats × steps_per_beat whole), where every step the
    source takes lands rather than passes; a run that ends elsewhere is simulated. A body
    change that changes nothing (``body_length`` equal to the ``swimmer`` config's, a
    ``body_volume_factor`` of 1) counts as none (:func:`run_identity`). From the longest run of a group down
    (by name among equals), each run is cut from the shortest simulated run at least as
    long, if that one is short enough, and is simulated otherwise; a source is never cut.
    """
    groups = {}
    for name, spec in runs.items():
        groups.setdefault(run_identity(spec, swimmer, ignoring=("beats",)), []).append(name)
    sources = {}
    for names in groups.values():
        longest_first = sorted(names, key=lambda name: (-runs[name].beats, name))
        simulated = longest_first[0]  # the shortest simulated run so far
        for name in longest_first[1:]:
            spec = runs[name]
            on_grid = math.isclose(spec.beats * spec.steps_per_beat, round(spec.beats * spec.steps_per_beat),
                                   rel_tol=0.0, abs_tol=1e-9)
            if on_grid and runs[simulated].beats <= PREFIX_MAX_RATIO * spec.beats:
                sources[name] = simulated
            else:
                simulated = name
    return sources


def shared_approach_groups(runs, swimmer):
    """{approach name: (approach spec, member names)} for the runs of ``runs`` ({name:
    RunSpec}) that differ in ``wall_force`` and ``beats`` alone (:func:`run_identity`), two
    or more of them with at least one force: the runs whose first steps, until the swimmer
    comes within the force's reach, are the same (:mod:`leishsim.dynamics.integrate`).

    The approach spec is the group's without the force, for the beats of its shortest run
    down to a whole number of largest steps, so that every step it takes is one each member
    takes (a step never crosses the grid of the largest step); a group whose shortest run
    is shorter than one largest step has none. The approach is named after its first
    member by name. Pass the runs that are simulated, not those cut from others.
    """
    groups = {}
    for name in sorted(runs):
        groups.setdefault(run_identity(runs[name], swimmer, ignoring=("beats", "wall_force")), []).append(name)
    approaches = {}
    for names in groups.values():
        specs = [runs[name] for name in names]
        if len(names) < 2 or not any(spec.wall_force > 0 for spec in specs):
            continue
        shortest = min(specs, key=lambda spec: spec.beats)
        largest_steps = math.floor(shortest.beats * shortest.steps_per_beat + 1e-9)
        if largest_steps < 1:
            continue
        approaches[names[0]] = (shortest.with_values(wall_force=0.0, beats=largest_steps / shortest.steps_per_beat),
                                names)
    return approaches
