"""Beat-averaged rate at which the beat plane turns toward or away from the wall normal.

Walker et al. (2019), §3.2, report that near the wall the beat plane turns to contain the
wall normal, more so for a large body. The long-time runs show it along one path; this
module gives the local picture. The frozen configuration (h, θ, tilt) of
:func:`~leishsim.swimmer.frames.tilted_orientation` is solved at n equally spaced phases
(as the phase planes are) and the rate of change of the tilt

    tilt = arcsin |x3·x̂1|,   ẋ3 = Ω × x3   ⇒   d tilt/dt = sgn(x3·x̂1) (Ω × x3)·x̂1 / cos(tilt)

is averaged over them. Negative means the beat plane turns toward the normal (the planar
configuration of the phase planes attracts), positive that it turns away.

Symmetry: the cell is mirror symmetric in its beat plane, so a free-space cell never
turns its beat plane (Ω ∥ x3) and the rate vanishes far from the wall; the tilt ±t give
the same rate; the pusher's rate is the puller's negated (time reversal).
"""

import numpy as np
import pandas as pd

from leishsim.analysis.phase_plane import averaging_error, contact_height, phase_times
from leishsim.dynamics.velocity import instantaneous_velocity
from leishsim.progress import Progress
from leishsim.swimmer.frames import tilted_orientation

COLUMNS = ("theta", "theta_over_pi", "h", "tilt", "min_gap", "masked", "tilt_rate", "tilt_rate_error")


def tilt_rate(orientation, angular_velocity):
    """d tilt/dt (radians per unit time) of the frame Q (3, 3) turning at Ω (3,), lab frame.

    Undefined (NaN) at zero tilt, where |x3·x̂1| has a corner; use a tilted frame.
    """
    normal = orientation[:, 2]
    cosine = np.sqrt(max(1.0 - normal[0] ** 2, 0.0))
    if normal[0] == 0.0 or cosine == 0.0:
        return np.nan
    return float(np.sign(normal[0]) * np.cross(angular_velocity, normal)[0] / cosine)


def phase_tilt_rates(swimmer, h, theta, tilt, *, n_phases, quadrature=None):
    """Instantaneous tilt rates of the frozen configuration at the n phase times, shape (n,)."""
    x0 = np.array([float(h), 0.0, 0.0])
    orientation = tilted_orientation(theta, tilt)
    rates = np.empty(n_phases)
    for k, t in enumerate(phase_times(swimmer, n_phases)):
        _, angular_velocity = instantaneous_velocity(swimmer, t, x0=x0, orientation=orientation,
                                                     quadrature=quadrature)
        rates[k] = tilt_rate(orientation, angular_velocity)
    return rates


def tilt_rate_table(swimmer, theta_values, h_values, tilt, *, n_phases, contact_gap, quadrature=None):
    """Beat-averaged tilt rate and its averaging error on the grid θ × h at one tilt.

    Configurations within ``contact_gap`` of the wall at any of 4n phases are masked (rate
    NaN), as in :func:`~leishsim.analysis.phase_plane.phase_plane_chunk`. Angles in
    radians, rates in radians per unit time (0.1 s). DataFrame with :data:`COLUMNS`.
    """
    theta_values, h_values = np.asarray(theta_values, dtype=float), np.asarray(h_values, dtype=float)
    progress = Progress(f"tilt rates at tilt {tilt / np.pi:.4g}π", theta_values.size * h_values.size,
                        unit="configurations")
    rows = []
    for theta in theta_values:
        edge = contact_height(swimmer, theta, n_phases=4 * n_phases, tilt=tilt)
        for h in np.asarray(h_values, dtype=float):
            row = {"theta": theta, "theta_over_pi": theta / np.pi, "h": h, "tilt": float(tilt), "min_gap": h - edge,
                   "masked": bool(h - edge < contact_gap), "tilt_rate": np.nan, "tilt_rate_error": np.nan}
            if not row["masked"]:
                samples = phase_tilt_rates(swimmer, h, theta, tilt, n_phases=n_phases, quadrature=quadrature)
                row["tilt_rate"] = float(samples.mean())
                row["tilt_rate_error"] = float(averaging_error(samples))
            rows.append(row)
            progress.update(len(rows), theta_over_pi=float(theta / np.pi), h=float(h))
    progress.finish(len(rows))
    return pd.DataFrame(rows, columns=list(COLUMNS))
