"""The phase-plane configuration: cell frame ↔ lab frame for a beat plane containing the wall normal.

The package conventions (README.md) and Walker et al. (2019), §2.6: the wall is x̂1 = 0 and the beat plane is
the lab plane x̂1x̂2 (x3 = x̂3). θ is the angle between the cell x1 axis and the
direction −x̂1 into the wall, so

    x1 = (−cos θ, sin θ, 0),   x2 = x3 × x1 = (−sin θ, −cos θ, 0),   x3 = x̂3,

θ = 0 points head-on into the wall, θ = π/2 parallel to it, θ = π straight away. The
flagellar base sits at x0 = (h, 0, 0). For a rotation Ω x̂3 of this frame,
dx1/dt = Ω x̂3 × x1 = −Ω (sin θ, cos θ, 0) = −Ω ∂x1/∂θ, hence θ̇ = −Ω₃ (the paper's
−θ̇ ≡ Ω̄₃).
"""

import numpy as np


def planar_orientation(theta):
    """Rotation Q (3, 3) whose columns are the cell axes x1, x2, x3 at angle θ (radians)."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[-c, -s, 0.0], [s, -c, 0.0], [0.0, 0.0, 1.0]])


def planar_configuration(h, theta):
    """Flagellar base x0 (3,) and orientation Q (3, 3) of the configuration (h, θ)."""
    return np.array([float(h), 0.0, 0.0]), planar_orientation(theta)


def planar_angle(orientation):
    """θ in (−π, π] of an orientation Q from the cell x1 axis projected on the lab x̂1x̂2 plane.

    Inverse of :func:`planar_orientation` for planar motion: θ = atan2(x1·x̂2, −x1·x̂1).
    """
    axis = np.asarray(orientation, dtype=float)[..., :, 0]
    return np.arctan2(axis[..., 1], -axis[..., 0])


def tilted_orientation(theta, tilt):
    """Q of the configuration θ with the beat plane turned by ``tilt`` (radians) about the
    cell x1 axis: tilt 0 is the planar configuration, whose beat plane contains the wall normal."""
    c, s = np.cos(tilt), np.sin(tilt)
    about_x1 = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    return planar_orientation(theta) @ about_x1


def beat_plane_tilt(orientation):
    """Angle (radians, in [0, π/2]) by which the beat plane misses the wall normal x̂1:
    arcsin |x3·x̂1|, zero when the beat plane contains the normal."""
    normal = np.asarray(orientation, dtype=float)[..., 0, 2]
    return np.arcsin(np.clip(np.abs(normal), 0.0, 1.0))
