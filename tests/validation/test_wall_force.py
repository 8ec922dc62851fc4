"""The repulsive wall force on a sphere against its closed form.

A sphere's zone between two heights has the area 2πa times their difference
(Archimedes), so the force per area g / (e^{d/l} − 1) along x̂1 on a sphere of radius a
with its centre at height H integrates to

    F1 = 2πa g ∫_{H−a}^{H+a} dz / (e^{z/l} − 1) = 2πa g l ln[(1 − e^{−(H+a)/l}) / (1 − e^{−(H−a)/l})],

F2 = F3 = 0, and by symmetry no torque about the centre: about a point c it is
(centre − c) × F. The force is left out beyond 14 ranges from the wall, which leaves
about e^{−(14 − gap/l)} of it: 1e-4 at the largest gap tested; the mesh's own error is
5e-5 at three refinements (9e-4 at two).
"""

import math

import numpy as np
import pytest

from leishsim.dynamics import WallForce
from leishsim.geometry import icosphere


def _sphere_force(radius, height, force):
    g, l = force.strength, force.range
    return 2 * math.pi * radius * g * l * math.log(-math.expm1(-(height + radius) / l)
                                                    / -math.expm1(-(height - radius) / l))


@pytest.mark.parametrize("gap", [0.01, 0.03, 0.1])
def test_the_force_on_a_sphere_near_the_wall_is_the_closed_form(gap):
    radius, force = 0.2, WallForce(1e3)
    centre = np.array([radius + gap, 0.04, -0.03])
    sphere = icosphere(3, radius=radius, centre=centre)
    about = np.array([0.05, -0.1, 0.2])
    total, torque = force.force_and_torque(sphere, about)
    exact = _sphere_force(radius, centre[0], force)
    assert total[0] == pytest.approx(exact, rel=3e-4)
    np.testing.assert_allclose(total[1:], 0.0, atol=1e-12 * exact)
    np.testing.assert_allclose(torque, np.cross(centre - about, [exact, 0.0, 0.0]), atol=3e-4 * exact * radius)


def test_a_sphere_that_touches_the_wall_is_an_error():
    # a vertex on the wall: the force there is unbounded, whatever the quadrature points see
    with pytest.raises(ValueError, match="touches the wall"):
        WallForce(1e3).force_and_torque(icosphere(2, radius=0.2, centre=(0.2, 0.0, 0.0)), np.zeros(3))


def test_the_default_force_law_is_the_studys():
    """Walker et al. (2019), its numerical scheme: f = g e^{−d/l} / (1 − e^{−d/l}) along the wall
    normal with l = 0.02 (0.2 µm), evaluated in the study's own form at half, one and three ranges."""
    force = WallForce(1e4)
    for gap in (0.01, 0.02, 0.06):
        studys = 1e4 * math.exp(-gap / 0.02) / (1.0 - math.exp(-gap / 0.02))
        assert force.density(gap) == pytest.approx(studys, rel=1e-13)
