"""The phase-plane configuration: cell frame ↔ lab frame, the angle θ and the roll ψ.

The package conventions (README.md) and Walker et al. (2019), §2.6: the wall is x̂1 = 0.
θ is the angle between the cell x1 axis and the direction −x̂1 into the wall; with the
beat plane containing the wall normal (roll ψ = 0) it is the lab plane x̂1x̂2 and

    x1 = (−cos θ, sin θ, 0),   x2 = x3 × x1 = (−sin θ, −cos θ, 0),   x3 = x̂3,

θ = 0 points head-on into the wall, θ = π/2 parallel to it, θ = π straight away. The
flagellar base sits at x0 = (h, 0, 0). For a rotation Ω x̂3 of this frame,
dx1/dt = Ω x̂3 × x1 = −Ω (sin θ, cos θ, 0) = −Ω ∂x1/∂θ, hence θ̇ = −Ω₃ (the paper's
−θ̇ ≡ Ω̄₃).

Off the phase plane the beat plane is rolled by ψ about the cell axis
(:func:`rolled_orientation`, Q = Q_planar(θ) R₁(ψ)), so that

    x1·x̂1 = −cos θ,   x2·x̂1 = −cos ψ sin θ,   x3·x̂1 = sin ψ sin θ,

and θ = arccos(−x1·x̂1), ψ = atan2(x3·x̂1, −x2·x̂1) (:func:`axis_angle`, :func:`roll_angle`).
The two are independent: a single "tilt" such as arcsin|x3·x̂1| = arcsin|sin ψ sin θ|
changes when the cell turns in its beat plane at fixed roll.
"""

import numpy as np


def planar_orientation(theta):
    """Rotation Q (3, 3) whose columns are the cell axes x1, x2, x3 at angle θ (radians)."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[-c, -s, 0.0], [s, -c, 0.0], [0.0, 0.0, 1.0]])


def planar_configuration(h, theta):
    """Flagellar base x0 (3,) and orientation Q (3, 3) of the configuration (h, θ)."""
    return np.array([float(h), 0.0, 0.0]), planar_orientation(theta)


def rolled_orientation(theta, roll):
    """Q of the configuration θ with the beat plane rolled by ψ = ``roll`` (radians) about the
    cell x1 axis: ψ = 0 is the planar configuration, whose beat plane contains the wall normal."""
    c, s = np.cos(roll), np.sin(roll)
    about_x1 = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    return planar_orientation(theta) @ about_x1


def axis_angle(orientation):
    """θ in [0, π] (radians) between the cell x1 axis of Q (…, 3, 3) and the direction −x̂1
    into the wall: atan2(|x1 × x̂1|, −x1·x̂1), which is arccos(−x1·x̂1) without its loss
    of precision near 0 and π."""
    axis = np.asarray(orientation, dtype=float)[..., :, 0]
    return np.arctan2(np.hypot(axis[..., 1], axis[..., 2]), -axis[..., 0])


def roll_angle(orientation):
    """ψ in (−π, π] (radians) of Q (…, 3, 3): the turn of the beat plane about the cell axis
    away from the plane that contains the axis and the wall normal, atan2(x3·x̂1, −x2·x̂1).
    Undefined (0 by atan2's convention) when the axis is along the normal (θ = 0 or π)."""
    normal_row = np.asarray(orientation, dtype=float)[..., 0, :]
    return np.arctan2(normal_row[..., 2], -normal_row[..., 1])


def orientation_rates(orientation, angular_velocity):
    """(θ̇, ψ̇) in radians per unit time of the frame Q (3, 3) turning at Ω (3,), lab frame.

    With ẋ_i = Ω × x_i: θ̇ = (Ω × x1)·x̂1 / sin θ, and for ψ = atan2(a, b) with a = x3·x̂1,
    b = −x2·x̂1: ψ̇ = (b ȧ − a ḃ)/(a² + b²). Both are NaN when the axis is along the wall
    normal (sin θ = 0), where neither angle has a derivative.
    """
    Q = np.asarray(orientation, dtype=float)
    omega = np.asarray(angular_velocity, dtype=float)
    a, b = Q[0, 2], -Q[0, 1]
    sine = np.hypot(Q[1, 0], Q[2, 0])
    if sine == 0.0:
        return np.nan, np.nan
    turning = np.cross(omega, Q.T)  # row i: Ω × x_i
    theta_rate = turning[0, 0] / sine
    roll_rate = (b * turning[2, 0] + a * turning[1, 0]) / (a * a + b * b)
    return float(theta_rate), float(roll_rate)
