"""Single-layer assembly: the Numba code equals its NumPy twin, and basic identities hold."""

import numpy as np
import pytest

from leishsim.geometry import capped_tube, ellipsoid, icosphere, merge
from leishsim.stokes import assembly, reference


@pytest.fixture(scope="module")
def body_and_flagellum():
    """A coarse cell near the wall: an ellipsoid and a bent thin tube, close to each other."""
    body = ellipsoid((0.55, 0.175, 0.175), 1, centre=(0.7, 0.0, 0.0))
    centreline = np.array([[0.02, 0.0, 0.0], [0.15, 0.03, 0.0], [0.3, 0.1, 0.0]]) + [1.25, 0.0, 0.0]
    flagellum = capped_tube(centreline, 0.015, n_bands=6, points_per_band=6, cap_rings=1)
    return merge(body, flagellum)


def lowered(mesh, gap):
    """``mesh`` moved along the wall normal until its lowest vertex is ``gap`` above the wall."""
    return mesh.transformed(np.eye(3), (gap - mesh.vertices[:, 0].min(), 0.0, 0.0))


@pytest.mark.parametrize("gap", [None, 0.02])
@pytest.mark.parametrize("kernel", ["stokeslet", "wall_image", "blakelet"])
def test_fast_assembly_matches_reference(body_and_flagellum, kernel, gap):
    """As placed (the body 0.15 above the wall: the image on its own points everywhere) and
    0.02 above it (the image on the Stokeslet's points near the wall, subdivided and Duffy)."""
    mesh = body_and_flagellum if gap is None else lowered(body_and_flagellum, gap)
    fast = assembly.single_layer_matrix(mesh, kernel=kernel)
    slow = reference.single_layer_matrix(mesh, kernel=kernel)
    assert np.max(np.abs(fast - slow)) <= 1e-12 * np.max(np.abs(slow))


def test_the_wall_image_takes_each_of_its_rules_on_the_lowered_cell(body_and_flagellum):
    """The rules the twin test compares: every one of them taken by some pair of the image, the
    Stokeslet's points (subdivision) included, at the gap of 0.02."""
    rules = assembly.pair_rules(lowered(body_and_flagellum, 0.02), kernel="wall_image")
    assert set(np.unique(rules)) == {assembly.FAR, assembly.REGULAR, assembly.REFINED}


def test_uniform_traction_of_a_sphere_gives_its_translation():
    """q = 3U/(2a) on a sphere of radius a drives exactly U on its surface (Stokes 1851)."""
    sphere = icosphere(3, radius=0.5)
    A = assembly.single_layer_matrix(sphere, kernel="stokeslet")
    velocity = (A @ np.tile([0.0, 3.0, 0.0], len(sphere.vertices))).reshape(-1, 3)
    # curved elements on 1280 faces: 6.1e-6 (2026-12-24)
    np.testing.assert_allclose(velocity, np.tile([0.0, 1.0, 0.0], (len(velocity), 1)), atol=1.5e-5)


def test_unknown_quadrature_setting_is_refused():
    with pytest.raises(ValueError, match="near_factr"):
        assembly.quadrature_arrays({"near_factr": 3.0})


def test_a_kernel_the_assembly_does_not_know_is_refused(body_and_flagellum):
    with pytest.raises(ValueError, match="knows the kernels.*stokeslet.*wall_image.*blakelet.*not 'oseen'"):
        assembly.single_layer_matrix(body_and_flagellum, kernel="oseen")
