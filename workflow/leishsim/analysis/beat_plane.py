"""Beat-averaged rate at which the beat plane rolls toward or away from the wall normal.

Walker et al. (2019), §3.2, report that near the wall the beat plane turns to contain the
wall normal, more so for a large body. The long-time runs show it along one path; this
module gives the local picture. The frozen configuration (h, θ, ψ) of
:func:`~leishsim.swimmer.frames.rolled_orientation` is solved at n equally spaced phases
(:func:`~leishsim.analysis.phase_plane.beat_averaged_column`, as the phase planes are), and
the rates of the height, of the axis angle θ and of the roll ψ
(:func:`~leishsim.swimmer.frames.orientation_rates`) are averaged over them. The roll is
the angle that §3.2 is about: ψ̇/ψ < 0 means the beat plane turns toward the normal (the
planar configuration of the phase planes attracts), > 0 that it turns away; θ̇ is the
in-plane turn, which a single tilt angle such as arcsin|x3·x̂1| would mix in.

Symmetry: the cell is mirror symmetric in its beat plane, so a free-space cell never
turns its beat plane (Ω ∥ x3) and ψ̇ vanishes far from the wall; the mirror x̂3 → −x̂3
maps ψ onto −ψ, so ψ̇ is odd in ψ and ḣ, θ̇ are even; the pusher's rates are the
puller's negated (time reversal).
"""

import numpy as np
import pandas as pd

from leishsim.analysis.phase_plane import beat_averaged_column
from leishsim.swimmer.frames import orientation_rates

#: the beat-averaged rates of :func:`roll_rate_table`, each with its averaging error
RATES = ("hdot", "thetadot", "rolldot")


def configuration_rates(orientation, velocity, angular_velocity):
    """(ḣ, θ̇, ψ̇) of the frame Q moving at (U, Ω), lab frame, radians per unit time."""
    return (velocity[0], *orientation_rates(orientation, angular_velocity))


def roll_rate_table(swimmer, theta_values, h_values, roll, *, n_phases, contact_gap, quadrature=None):
    """Beat-averaged ḣ, θ̇, ψ̇ and their averaging errors on the grid θ × h at one roll ψ.

    Configurations within ``contact_gap`` of the wall at any of 4n phases are masked
    (rates NaN), as in the phase planes. Angles in radians, rates per unit time (0.1 s).
    DataFrame: theta_over_pi and the columns of
    :func:`~leishsim.analysis.phase_plane.beat_averaged_column` with :data:`RATES`.
    """
    columns = [beat_averaged_column(swimmer, h_values, theta, rates=configuration_rates, names=RATES,
                                    n_phases=n_phases, contact_gap=contact_gap, roll=roll, quadrature=quadrature)
               for theta in np.asarray(theta_values, dtype=float)]
    table = pd.concat(columns, ignore_index=True)
    return table.assign(theta_over_pi=table["theta"] / np.pi)
