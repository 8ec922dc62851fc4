"""Long-time trajectories near the wall: configuration along a run, period means, outcomes, contact.

Walker et al. (2019), §3.2, §3.5, Fig. 8 and Appendix C. A trajectory table of
:func:`leishsim.dynamics.simulate` is read as the configuration of
:mod:`leishsim.swimmer.frames` (:func:`configuration_path`): the height h of the flagellar
base, the angle θ of the cell axis from the direction into the wall and the roll ψ of
the beat plane about the axis, reported separately.

Along a run the beat is smoothed by a running mean over one period
(:func:`running_period_mean`, written h̄(t), θ̄(t), ψ̄(t)); this is not the beat average
of a frozen configuration (:mod:`leishsim.analysis.phase_plane`), whose state does not move.

Outcome of a run (:func:`classify`), from h̄(t) and θ̄(t) and their mean rates of change
r and ω over the last ``SETTLE_BEATS`` beats:

- "contact": the run stopped because the swimmer reached the wall (status "contact");
- "deflected": r > ``STABLE_RATE`` and h̄ ended more than ``DEFLECTION_RISE`` above its
  lowest value;
- "stable near wall": |r| ≤ ``STABLE_RATE`` and |ω| ≤ ``STABLE_TURN_RATE`` over at least
  ``SETTLE_BEATS`` beats, with h̄ below ``NEAR_WALL`` (a cell still turning is not settled);
- "undetermined": none of these (a longer run is needed).

``STABLE_RATE`` = 0.002 (0.2 µm/s) is 1.3 % of the free swimming speed;
``STABLE_TURN_RATE`` = 0.005 rad per time unit (3° per second) turns θ by 0.01π in ten beats.

The study's window (:func:`window_drifts`): the only duration the study gives for a
long-time run is about 1.4 s (its Fig. 8, ``STUDY_RUN_TIME``), 39 beats at 28 Hz. Over beats
``STUDY_WINDOW`` = 10–40 of a run (the first approach left out) and over the rest, the
drift of h̄ and θ̄ is the slope of a straight line fitted to the running means, per beat;
with the range of h̄ over the window, whether h̄ was steady in it (its drift within
``STABLE_RATE``, the rule :func:`classify` applies to height) and the outcome the run
would have had had it stopped at beat 40 (:func:`classify` of its first 40 beats, which
also asks θ̄ to be settled), they say whether a run of the study's length would have
looked like swimming at a constant separation. A run leaves visibly
(``leaving_beat``) when h̄ first stands ``DEFLECTION_RISE`` above its lowest value so far.
"""

import numpy as np
import pandas as pd

from leishsim.analysis.convergence import richardson
from leishsim.dynamics.integrate import trajectory_state
from leishsim.dynamics.velocity import lab_mesh
from leishsim.swimmer.frames import axis_angle, roll_angle

SETTLE_BEATS = 3
DEFLECTION_RISE = 0.05
STABLE_RATE = 0.002
STABLE_TURN_RATE = 0.005
NEAR_WALL = 1.0
OUTCOMES = ("contact", "deflected", "stable near wall", "undetermined")
STUDY_RUN_TIME = 14.0  # time units (0.1 s): the study's 1.4 s
STUDY_WINDOW = (10.0, 40.0)


def _orientations(trajectory):
    return np.stack([trajectory[[f"q_{i}{j}" for j in (1, 2, 3)]].to_numpy() for i in (1, 2, 3)], axis=1)


def configuration_path(trajectory):
    """Columns t, x0_1, x0_2, h, theta, roll (radians) of a trajectory table; the roll is
    unwrapped along the run, so that a beat plane turning through ±π stays continuous."""
    orientations = _orientations(trajectory)
    return pd.DataFrame({"t": trajectory["t"].to_numpy(), "x0_1": trajectory["x0_1"].to_numpy(),
                         "x0_2": trajectory["x0_2"].to_numpy(), "h": trajectory["x0_1"].to_numpy(),
                         "theta": axis_angle(orientations), "roll": np.unwrap(roll_angle(orientations))})


def running_period_mean(path, period, samples_per_period=64):
    """Running means over one beat period of every column of ``path`` (column t first).

    The path is resampled linearly on a uniform grid of ``samples_per_period`` points
    per period, then averaged over a centred window of one period; the result covers
    [t₀ + T/2, t_end − T/2] and is empty for a run shorter than one period.
    """
    t = path["t"].to_numpy()
    step = period / samples_per_period
    grid = np.arange(t[0], t[-1] + 0.5 * step, step)
    if len(grid) <= samples_per_period:
        return pd.DataFrame(columns=path.columns)
    kernel = np.ones(samples_per_period + 1)
    kernel[[0, -1]] = 0.5  # trapezoidal weights over exactly one period
    kernel /= kernel.sum()
    averaged = {"t": np.convolve(grid, kernel, mode="valid")}
    for column in path.columns.drop("t"):
        values = np.interp(grid, t, path[column].to_numpy())
        averaged[column] = np.convolve(values, kernel, mode="valid")
    return pd.DataFrame(averaged)


def classify(trajectory, period):
    """Outcome of a run, one of :data:`OUTCOMES` (rule in the module docstring)."""
    if trajectory["status"].iloc[-1] == "contact":
        return "contact"
    averaged = running_period_mean(configuration_path(trajectory), period)
    if len(averaged) < 2:
        return "undetermined"
    h, theta, t = (averaged[column].to_numpy() for column in ("h", "theta", "t"))
    recent = t >= t[-1] - SETTLE_BEATS * period
    span = max(t[-1] - t[recent][0], 1e-300)
    rate, turn_rate = (h[-1] - h[recent][0]) / span, (theta[-1] - theta[recent][0]) / span
    if rate > STABLE_RATE and h[-1] - h.min() > DEFLECTION_RISE:
        return "deflected"
    settled = abs(rate) <= STABLE_RATE and abs(turn_rate) <= STABLE_TURN_RATE
    if t[-1] - t[0] >= SETTLE_BEATS * period and settled and h[-1] < NEAR_WALL:
        return "stable near wall"
    return "undetermined"


def study_window(frequency):
    """The study's window as the note quotes it: {"start", "end"} (beats of
    :data:`STUDY_WINDOW`) and "beats", the study's run in beats at ``frequency`` (per time unit)."""
    return {"start": STUDY_WINDOW[0], "end": STUDY_WINDOW[1], "beats": STUDY_RUN_TIME * frequency}


def window_drifts(trajectory, period):
    """The run over the study's window and after it (module docstring), as a dict.

    Keys (slopes per beat, angles over π; NaN where the running means do not cover the
    window, or extend less than a beat past it for the ``rest_…`` ones):
    ``window_h_drift``, ``window_theta_drift_over_pi``, ``window_h_range`` (beats
    10–40), ``window_steady_height`` (|window_h_drift| ≤ STABLE_RATE · period; False where
    the window is not covered), ``rest_h_drift``, ``rest_theta_drift_over_pi`` (beat 40 to the end),
    ``outcome_at_window_end`` (:func:`classify` of the rows up to beat 40; "" for a run
    that ends sooner) and ``leaving_beat`` (NaN if h̄ never rises that far).
    """
    path = configuration_path(trajectory)
    averaged = running_period_mean(path, period)
    result = dict.fromkeys(["window_h_drift", "window_theta_drift_over_pi", "window_h_range", "rest_h_drift",
                            "rest_theta_drift_over_pi", "leaving_beat"], np.nan)
    result.update(outcome_at_window_end="", window_steady_height=False)
    if len(averaged) < 2:
        return result
    beats = (averaged["t"].to_numpy() - path["t"].iloc[0]) / period
    h, theta = averaged["h"].to_numpy(), averaged["theta"].to_numpy() / np.pi
    start, end = STUDY_WINDOW
    rising = np.flatnonzero(h - np.minimum.accumulate(h) > DEFLECTION_RISE)
    if len(rising):
        result["leaving_beat"] = float(beats[rising[0]])
    if beats[0] <= start and beats[-1] >= end:
        window = (beats >= start) & (beats <= end)
        result.update(window_h_drift=float(np.polyfit(beats[window], h[window], 1)[0]),
                      window_theta_drift_over_pi=float(np.polyfit(beats[window], theta[window], 1)[0]),
                      window_h_range=float(np.ptp(h[window])))
        result["window_steady_height"] = bool(abs(result["window_h_drift"]) <= STABLE_RATE * period)
        # the rows up to beat 40 end in a running state: no contact within them
        result["outcome_at_window_end"] = classify(
            trajectory[(trajectory["t"] - path["t"].iloc[0]) <= end * period * (1 + 1e-9)], period)
    if beats[-1] >= end + 1.0:
        rest = beats >= end
        result.update(rest_h_drift=float(np.polyfit(beats[rest], h[rest], 1)[0]),
                      rest_theta_drift_over_pi=float(np.polyfit(beats[rest], theta[rest], 1)[0]))
    return result


def contact_point(swimmer, row):
    """Where the swimmer is closest to the wall at trajectory row ``row``.

    Returns a dict: part ("body" or "flagellum"), gap (its height above the wall),
    arclength (along the flagellum from the base, NaN on the body) and
    distance_from_tip (flagellum length − arclength).
    """
    t, x0, orientation = trajectory_state(row)
    mesh = lab_mesh(swimmer, t, x0, orientation)
    lowest = int(np.argmin(mesh.vertices[:, 0]))
    gap = float(mesh.vertices[lowest, 0])
    length = swimmer.morphology.flagellum_length
    if lowest < swimmer.n_body_vertices:
        return {"part": "body", "gap": gap, "arclength": np.nan, "distance_from_tip": np.nan}
    phase = swimmer.beat.phase(t)
    point = orientation.T @ (mesh.vertices[lowest] - x0)
    centreline = swimmer.centreline(phase)
    nearest = int(np.argmin(np.linalg.norm(centreline - point, axis=1)))
    arclength = min(swimmer.beat.arclength(centreline[nearest, 0], phase), length)
    return {"part": "flagellum", "gap": gap, "arclength": arclength, "distance_from_tip": length - arclength}


def run_summary(cell, trajectory):
    """Outcome, end state and (for contact) the contact point of one run, as a dict.

    Times count from the run's start. End state: h̄, θ̄/π and ψ̄/π over the last period
    where the run is longer than one, else the last row's; the initial θ and ψ are the
    first row's; the lowest h̄ and its time show whether a run lingers near the wall
    before it leaves; the drifts over the study's window and after it are
    :func:`window_drifts`'s.
    """
    path = configuration_path(trajectory)
    start = path.iloc[0]
    averaged = running_period_mean(path, cell.period)
    smooth = averaged if len(averaged) else path
    end, lowest = smooth.iloc[-1], smooth.loc[smooth["h"].idxmin()]
    summary = {"outcome": classify(trajectory, cell.period), "duration": float(path["t"].iloc[-1] - start["t"]),
               "initial_theta_over_pi": float(start["theta"] / np.pi),
               "initial_roll_over_pi": float(start["roll"] / np.pi),
               "lowest_h": float(lowest["h"]), "lowest_h_time": float(lowest["t"] - start["t"]),
               "final_h": float(end["h"]), "final_theta_over_pi": float(end["theta"] / np.pi),
               "final_roll_over_pi": float(end["roll"] / np.pi), "min_gap": float(trajectory["min_gap"].min())}
    point = {"part": "", "gap": np.nan, "arclength": np.nan, "distance_from_tip": np.nan}
    if summary["outcome"] == "contact":
        point = contact_point(cell, trajectory.iloc[-1])
    return {**summary, **window_drifts(trajectory, cell.period),
            **{f"contact_{key}": value for key, value in point.items()}}


def lab_parts(cell, row):
    """The body and flagellum meshes of a trajectory row in the lab frame: a dict part -> mesh."""
    t, x0, orientation = trajectory_state(row)
    return {"body": cell.body.transformed(orientation, x0),
            "flagellum": cell.flagellum(cell.beat.phase(t)).transformed(orientation, x0)}


def start_and_end_meshes(cell, trajectory):
    """:func:`lab_parts` at the first and the last row."""
    return [lab_parts(cell, trajectory.iloc[index]) for index in (0, -1)]


def running_mean_difference(trajectory, reference, period):
    """How far the running period means of ``trajectory`` stray from those of ``reference``
    (the same run at a smaller step, say): a dict of the largest |Δh̄|, |Δθ̄|/π and |Δψ̄|/π
    over their common span, the same at its end (``final_…``) and the span in beats.

    The means are compared at the reference's sample times, the run's interpolated linearly.
    """
    ours = running_period_mean(configuration_path(trajectory), period)
    theirs = running_period_mean(configuration_path(reference), period)
    if len(ours) < 2 or len(theirs) < 2:
        raise ValueError("both runs need more than one period to compare their running means")
    t = theirs["t"].to_numpy()
    common = t[(t >= ours["t"].iloc[0]) & (t <= ours["t"].iloc[-1])]
    result = {"beats": float((common[-1] - common[0]) / period)}
    for column, scale, key in (("h", 1.0, "h"), ("theta", np.pi, "theta_over_pi"), ("roll", np.pi, "roll_over_pi")):
        difference = np.abs(np.interp(common, ours["t"], ours[column]) - np.interp(common, t, theirs[column])) / scale
        result[f"max_difference_{key}"] = float(difference.max())
        result[f"final_difference_{key}"] = float(difference[-1])
    return result


def step_check(trajectories, steps_per_beat, period):
    """The step-convergence control of one run at two or three steps, as a dict.

    ``trajectories``: the run at the production step, a smaller one and optionally a
    smaller one still, with ``steps_per_beat`` (increasing) of each. The first two are
    compared by :func:`running_mean_difference`. With a third, the roll drift
    Δψ̄ = ψ̄(t_e) − ψ(0) at each step, t_e the latest time all three running means reach,
    gives the observed order p and the extrapolated drift (Richardson, as the near-contact
    study extrapolates over meshes: :func:`leishsim.analysis.convergence.richardson`;
    NaN where the three show no asymptotic order): keys ``{production, refined,
    finest}_roll_drift_over_pi``, ``drift_beats`` (t_e in beats), ``observed_order_roll``
    and ``extrapolated_roll_drift_over_pi``, NaN for a check of two runs.
    """
    result = running_mean_difference(trajectories[0], trajectories[1], period)
    keys = [f"{run}_roll_drift_over_pi" for run in ("production", "refined", "finest")]
    result.update(dict.fromkeys([*keys, "drift_beats", "observed_order_roll", "extrapolated_roll_drift_over_pi"],
                                np.nan))
    if len(trajectories) == 2:
        return result
    paths = [configuration_path(trajectory) for trajectory in trajectories]
    means = [running_period_mean(path, period) for path in paths]
    if min(len(mean) for mean in means) < 2:
        raise ValueError("the step check's runs need more than one period each to compare their roll drift")
    end = min(mean["t"].iloc[-1] for mean in means)
    drifts = [float(np.interp(end, mean["t"], mean["roll"]) - path["roll"].iloc[0]) / np.pi
              for mean, path in zip(means, paths)]
    order, extrapolated = richardson(drifts, [float(steps) for steps in steps_per_beat])
    result.update(zip(keys, drifts))
    result.update(drift_beats=float((end - paths[0]["t"].iloc[0]) / period), observed_order_roll=order,
                  extrapolated_roll_drift_over_pi=extrapolated)
    return result


SWEEP_END_COLUMNS = ("sweep", "end", "parameter", "value", "outcome", "duration", "final_theta_over_pi",
                     "final_h", "turn_over_pi", "rise")


def sweep_ends(table, parameters):
    """The smallest and largest value of each sweep (Appendix C), from the run table.

    ``table``: :func:`run_summary` rows with their run specs, sweep members named
    "sweep/000", … and carrying the swept parameter as a column; ``parameters``: {sweep:
    swept parameter}. One row per sweep and end ("smallest", "largest") with
    :data:`SWEEP_END_COLUMNS`: the member's outcome, duration and end state (running means),
    its turn θ_end/π − θ_start/π and its rise h_end − h_start.
    """
    rows = []
    for sweep, parameter in parameters.items():
        members = table[table["run"].astype(str).str.startswith(f"{sweep}/")]
        if members.empty or parameter not in members:
            raise ValueError(f"the run table has no member of sweep {sweep!r} with a column {parameter!r}")
        members = members.sort_values(parameter)
        for end, member in (("smallest", members.iloc[0]), ("largest", members.iloc[-1])):
            rows.append((sweep, end, parameter, float(member[parameter]), member["outcome"],
                         float(member["duration"]), float(member["final_theta_over_pi"]), float(member["final_h"]),
                         float(member["final_theta_over_pi"] - member["theta_over_pi"]),
                         float(member["final_h"] - member["h"])))
    return pd.DataFrame(rows, columns=list(SWEEP_END_COLUMNS))
