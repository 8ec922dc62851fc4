"""Beat-averaged phase planes ḣ = F(h, θ), θ̇ = G(h, θ) of a swimmer near the wall.

Walker et al. (2019), §2.6 (after Ramia et al. 1993): the configuration (h, θ) of
:mod:`leishsim.swimmer.frames` is frozen over one beat period T, the force- and
torque-free instantaneous velocities are computed at n equally spaced phases
t_k = kT/n, and their planar components are averaged:

    F(h, θ) = (1/n) Σ_k U₁(t_k),   G(h, θ) = −(1/n) Σ_k Ω₃(t_k),

U the velocity of the flagellar base x0 and Ω the angular velocity (lab frame). The
instantaneous velocities are smooth and periodic in t, so the equally weighted
average converges faster than any power of 1/n; the difference between the n-point
and the n/2-point averages (every other phase) bounds the error of the n-point one
and is reported with it.

Symmetry: the mirror x̂2 → −x̂2 maps the configuration (h, θ) onto (h, −θ) with the
cell's x2 axis reversed, which is the same cell half a beat later (x2 is odd in
sin(kξ + φ) − sin φ under φ → φ + π). So F(h, −θ) = F(h, θ) and G(h, −θ) = −G(h, θ),
and θ ∈ [0, π] covers the plane.
"""

import numpy as np
import pandas as pd

from leishsim.dynamics.velocity import instantaneous_velocity, lab_mesh, minimum_gap, single_use_velocity
from leishsim.progress import Progress
from leishsim.swimmer.frames import rolled_orientation
from leishsim.swimmer.promastigote import VirtualPromastigote

#: columns of :func:`phase_plane_chunk`
COLUMNS = ("h", "theta", "roll", "min_gap", "masked", "hdot", "thetadot", "hdot_error", "thetadot_error")


def phase_times(swimmer, n_phases):
    """The n equally spaced times t_k = kT/n of one beat period T, shape (n,)."""
    if not (isinstance(n_phases, (int, np.integer)) and n_phases >= 2 and n_phases % 2 == 0):
        raise ValueError(f"n_phases must be an even integer ≥ 2, got {n_phases!r}")
    return np.arange(n_phases) * (swimmer.period / n_phases)


def contact_height(swimmer, theta, *, n_phases, roll=0.0):
    """Smallest h at which none of n equally spaced phases reaches the wall.

    The gap of the frozen configuration is h + min over phases and surface points of
    x̂1·(Q y_cell), so the boundary of the masked region is this h for every θ (and
    roll ψ, radians, of :func:`~leishsim.swimmer.frames.rolled_orientation`).
    """
    orientation = rolled_orientation(theta, roll)
    lowest = min(minimum_gap(lab_mesh(swimmer, t, np.zeros(3), orientation)) for t in phase_times(swimmer, n_phases))
    return -lowest


def planar_rates(orientation, velocity, angular_velocity):
    """(ḣ, θ̇) = (U₁, −Ω₃) of a planar configuration (lab frame; ``orientation`` unused)."""
    return velocity[0], -angular_velocity[2]


def phase_samples(swimmer, x0, orientation, rates, *, n_phases, quadrature=None, keep_states=True, phases=None):
    """``rates(orientation, U, Ω)`` of the frozen configuration (x0, Q) at the n phase times
    (or at those of the indices ``phases`` only): array (n, k) for k rates, a row per phase
    solved. Raises ValueError if any phase reaches the wall.

    Without ``keep_states`` each phase is solved directly and no phase state is built
    (:func:`~leishsim.dynamics.velocity.single_use_velocity`): for a caller that meets every
    phase once, such as a refinement study on meshes of a few GB per state.
    """
    velocity_of = instantaneous_velocity if keep_states else single_use_velocity
    times = phase_times(swimmer, n_phases)
    samples = []
    for t in times if phases is None else times[np.asarray(phases, dtype=int)]:
        velocity, angular_velocity = velocity_of(swimmer, t, x0=x0, orientation=orientation, quadrature=quadrature)
        samples.append(rates(orientation, velocity, angular_velocity))
    return np.array(samples, dtype=float)


def averaging_error(samples):
    """|n-point average − n/2-point average| of phase samples (n, …), per component."""
    samples = np.asarray(samples)
    return np.abs(samples.mean(axis=0) - samples[::2].mean(axis=0))


def beat_averaged_column(swimmer, h_values, theta, *, rates, names, n_phases, contact_gap, roll=0.0,
                         quadrature=None):
    """Beat averages of ``rates`` and their averaging errors at (h, θ, ψ) for every h in
    ``h_values``: the one loop behind the phase planes and the roll-rate map.

    ``rates(orientation, U, Ω)`` returns len(``names``) rates of a frozen configuration
    (:func:`phase_samples`). A configuration whose gap to the wall falls below
    ``contact_gap`` at any of 4n equally spaced phases (h below :func:`contact_height`) is
    masked (``masked`` True, rates NaN) and not solved. DataFrame, one row per h: h,
    theta, roll (radians), min_gap, masked, each name, and each name + "_error".
    """
    edge = contact_height(swimmer, theta, n_phases=4 * n_phases, roll=roll)
    orientation = rolled_orientation(theta, roll)
    h_values = np.asarray(h_values, dtype=float)
    progress = Progress(f"frozen configurations at θ = {theta / np.pi:.4g}π, ψ = {roll / np.pi:.4g}π",
                        len(h_values), unit="heights")
    rows = []
    for h in h_values:
        row = {"h": h, "theta": float(theta), "roll": float(roll), "min_gap": h - edge,
               "masked": bool(h - edge < contact_gap)}
        averages = errors = np.full(len(names), np.nan)
        if not row["masked"]:
            samples = phase_samples(swimmer, np.array([h, 0.0, 0.0]), orientation, rates, n_phases=n_phases,
                                    quadrature=quadrature)
            averages, errors = samples.mean(axis=0), averaging_error(samples)
        row.update(zip(names, averages.tolist()))
        row.update(zip((f"{name}_error" for name in names), errors.tolist()))
        rows.append(row)
        progress.update(len(rows), h=float(h), masked=row["masked"])
    progress.finish(len(rows))
    return pd.DataFrame(rows)


def phase_plane_chunk(swimmer, h_values, thetas, *, n_phases, contact_gap, quadrature=None):
    """F, G and their averaging errors at (h, θ) for every h in ``h_values`` and θ in
    ``thetas`` (radians; :func:`beat_averaged_column` of the planar rates, one θ after
    another): a DataFrame with :data:`COLUMNS`. The swimmer's phase states are built at the
    first θ and met again at every other, so a job of several angles pays for them once."""
    columns = [beat_averaged_column(swimmer, h_values, theta, rates=planar_rates, names=("hdot", "thetadot"),
                                    n_phases=n_phases, contact_gap=contact_gap, quadrature=quadrature)
               for theta in np.atleast_1d(np.asarray(thetas, dtype=float))]
    return pd.concat(columns, ignore_index=True)[list(COLUMNS)]


def time_reversed(field):
    """The phase plane of the time-reversed swimmer (pusher for puller, and back), from a
    field with :data:`COLUMNS`: F and G negated, their averaging errors, the gaps and the
    mask kept.

    Why it is exact: the reversed beat's shape at t is the original's at −t, and its surface
    velocity the original's at −t negated; Stokes flow is linear and instantaneous, so each
    instantaneous (U, Ω) is the original's at −t negated. The phases t_k = kT/n map onto
    themselves under t → −t (mod T), so each n-point average, the n/2-point one of every
    other phase and the gap over 4n phases are the original's, the averages negated
    (tests/validation/test_phase_plane.py checks it on points computed from both beats).
    """
    reversed_field = field.copy()
    reversed_field[["hdot", "thetadot"]] = -field[["hdot", "thetadot"]]
    return reversed_field


#: the keys of a phase-plane config entry that its field depends on
FIELD_KEYS = ("mode", "body_volume_factor", "h", "theta_over_pi")


def time_reversal_sources(planes):
    """{plane: source} for every plane of ``planes`` (config ``phase_planes: planes``) whose
    field is another's time-reversed (:func:`time_reversed`): a pusher plane with the body,
    h grid and θ grid of a puller plane (the first such, in config order). Those are derived,
    not computed; a pusher plane without such a twin is computed from its own beat."""
    sources = {}
    for name, plane in planes.items():
        if plane["mode"] != "pusher":
            continue
        for source, candidate in planes.items():
            if candidate["mode"] == "puller" and all(candidate[key] == plane[key] for key in FIELD_KEYS[1:]):
                sources[name] = source
                break
    return sources


def theta_chunks(points, per_job):
    """The θ-grid indices of each chunk job, ``per_job`` consecutive angles to a job (the last
    may have fewer): a list of index lists covering range(points)."""
    if not (isinstance(per_job, (int, np.integer)) and per_job >= 1):
        raise ValueError(f"thetas_per_job must be an integer ≥ 1, got {per_job!r}")
    return [list(range(first, min(points, first + per_job))) for first in range(0, points, per_job)]


def grid_values(grid):
    """The evenly spaced values of a config grid {start, stop, points}, shape (points,)."""
    if grid["stop"] < grid["start"]:
        raise ValueError(f"grid stop {grid['stop']} is below its start {grid['start']}")
    return np.linspace(grid["start"], grid["stop"], grid["points"])


def clear_heights(swimmer, thetas, *, n_phases, contact_gap):
    """For each angle of ``thetas`` (radians, (m,)), the height above which the mask of
    :func:`beat_averaged_column` surely leaves a configuration to solve: the contact height
    at its 4n phases from the exact surfaces
    (:meth:`~leishsim.swimmer.promastigote.VirtualPromastigote.lowest_points`, at most 0.007
    below the mesh's), plus ``contact_gap``. Shape (m,); cheap enough for the workflow to
    check every plane's grid when it reads the config."""
    thetas = np.atleast_1d(np.asarray(thetas, dtype=float))
    orientations = np.stack([rolled_orientation(theta, 0.0) for theta in thetas])
    return contact_gap - swimmer.lowest_points(phase_times(swimmer, 4 * n_phases), orientations).min(axis=1)


def grid_problem(swimmer, plane, *, n_phases, contact_gap):
    """Why the grids of a phase-plane config entry are refused, as (key, problem, what is
    allowed), or None: a grid whose stop is below its start, an h grid whose every point
    is surely masked, its highest h below :func:`clear_heights` at every θ by more than a
    flagellum diameter (the surfaces' heights lie at most 0.007 above the mesh's), or a
    trajectory start outside the grids, where the field is unknown."""
    for key in ("h", "theta_over_pi"):
        if plane[key]["stop"] < plane[key]["start"]:
            return key, "the grid's stop is below its start", "stop ≥ start"
    lowest_clear = clear_heights(swimmer, np.pi * grid_values(plane["theta_over_pi"]), n_phases=n_phases,
                                 contact_gap=contact_gap).min()
    if grid_values(plane["h"]).max() < lowest_clear - swimmer.morphology.flagellum_diameter:
        return ("h", "every point of the grid reaches the wall at some phase of the beat (below contact at every "
                "θ of the plane), so the plane has no point to solve",
                f"a grid reaching above h = {lowest_clear:.3g}, the lowest height clear of the wall at the plane's "
                "angles")
    theta, h = plane["theta_over_pi"], plane["h"]
    outside = [start for start in plane["starts"]
               if not (theta["start"] <= start[0] <= theta["stop"] and h["start"] <= start[1] <= h["stop"])]
    if outside:
        return ("starts", f"{len(outside)} trajectory start(s) outside the plane's grid, first {outside[0]}, where "
                "the field is unknown (the trajectory would end where it starts)",
                f"[θ/π, h] with θ/π in [{theta['start']:g}, {theta['stop']:g}] and h in [{h['start']:g}, {h['stop']:g}]")
    return None


def plane_swimmer(swimmer, beat, plane):
    """The swimmer of a phase-plane config entry: the ``swimmer`` and ``beat`` sections
    (dicts) with the plane's ``mode`` and its body volume scaled by ``body_volume_factor``."""
    cell = VirtualPromastigote.from_config(swimmer, {**beat, "mode": plane["mode"]})
    factor = plane["body_volume_factor"] ** (1.0 / 3.0)
    return VirtualPromastigote(cell.morphology.with_body_scaled(factor), cell.beat)
