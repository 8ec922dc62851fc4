"""The Blakelet against classical results for a point force near a no-slip wall.

- Lorentz's reflection (Lorentz 1907; Happel & Brenner 1965, §7-4): the wall's image
  flow at the pole of a Stokeslet at height h is W = G_blake − G_stokes with
  W_⊥ = −3/(2h) and W_∥ = −3/(4h), i.e. the point-particle mobility corrections
  1 − 9a/(8h) and 1 − 9a/(16h) for a sphere of radius a (u = F/(6πa)(1 + 3aW/4)).
- Blake (1971): far from the force, along a ray into the fluid, the flow of a
  wall-parallel force decays like ρ⁻² (a stresslet) and that of a wall-normal force
  like ρ⁻³ (a potential and a Stokes doublet); in free space both decay like ρ⁻¹.
"""

import numpy as np
import pytest

from leishsim.stokes.kernels import blakelet, stokeslet


@pytest.mark.parametrize("height", [0.3, 1.0, 7.5])
def test_image_flow_at_the_pole_is_lorentz_reflection(height):
    pole = np.array([height, 0.4, -0.2])
    field = pole + np.array([0.0, 1e-7, 0.0]) * height  # the image flow is smooth at the pole
    image = blakelet(field, pole) - stokeslet(field, pole)
    expected = np.diag([-3 / (2 * height), -3 / (4 * height), -3 / (4 * height)])
    np.testing.assert_allclose(image, expected, atol=1e-6 / height, rtol=0)


def decay_exponent(force_direction, height=1.0):
    distances = np.array([1e2, 1e3, 1e4])
    pole = np.array([height, 0.0, 0.0])
    ray = np.array([0.5, 1.0, 0.3])
    speeds = [np.linalg.norm(blakelet(pole + d * ray, pole) @ force_direction) for d in distances]
    return np.polyfit(np.log(distances), np.log(speeds), 1)[0]


def test_far_field_of_a_wall_parallel_force_decays_as_inverse_square():
    assert decay_exponent(np.array([0.0, 1.0, 0.0])) == pytest.approx(-2.0, abs=1.5e-3)  # 6.2e-4 off (2026-12-24)


def test_far_field_of_a_wall_normal_force_decays_as_inverse_cube():
    assert decay_exponent(np.array([1.0, 0.0, 0.0])) == pytest.approx(-3.0, abs=1e-2)  # 4.9e-3 off (2026-12-24)
