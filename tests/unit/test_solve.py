"""The solves' bookkeeping: mobility = inverse resistance, null-space deflation, refusals,
the preconditioned GMRES, the free-space operator moved near the wall and the cell-frame solve."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from leishsim.dynamics import WallForce, instantaneous_velocity
from leishsim.dynamics.velocity import (instantaneous_solve, lab_mesh, phase_state, release_phase_states,
                                       single_use_velocity)
from leishsim.geometry import capped_tube, icosphere, merge
import leishsim.dynamics.velocity as velocity
import leishsim.stokes.solve as solve
from leishsim.stokes.solve import (SingleLayer, dense_factor, plus_rotated_blocks, resistance_matrix, solve_dense,
                                   solve_mobility, solve_preconditioned)
from leishsim.stokes.surface_integrals import element_geometry
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote


@pytest.fixture(scope="module")
def two_part_body():
    body = icosphere(1, radius=0.3, centre=(0.5, 0.0, 0.0))
    tail = capped_tube(np.array([[0.5, 0.32, 0.0], [0.5, 1.0, 0.0]]), 0.02, n_bands=8, points_per_band=6, cap_rings=1)
    return merge(body, tail)


def test_mobility_inverts_the_resistance_matrix(two_part_body):
    centre = (0.5, 0.2, 0.0)
    R = resistance_matrix(two_part_body, wall=True, centre=centre)
    load = np.array([0.3, -1.0, 0.5, 0.02, 0.1, -0.05])
    mobility = solve_mobility(two_part_body, wall=True, centre=centre, force=load[:3], torque=load[3:])
    motion = np.concatenate([mobility.velocity, mobility.angular_velocity])
    np.testing.assert_allclose(R @ motion, load, atol=1e-9 * np.abs(load).max())


def test_each_closed_part_carries_no_mean_normal_density(two_part_body):
    """The single layer's null mode (q ∝ n on each closed part) is deflated away."""
    mobility = solve_mobility(two_part_body, wall=True, centre=(0.5, 0.0, 0.0), force=(1.0, 0.0, 0.0))
    geometry = element_geometry(two_part_body)
    normals = np.cross(geometry[:, 1] - geometry[:, 0], geometry[:, 2] - geometry[:, 0])
    n_body = 42  # vertices of the icosphere, listed first by merge
    # the flux on flat faces of the mean vertex density, not the solver's quadrature: 4.4e-7 on the
    # body and 2.5e-5 on the tail (2026-12-24)
    for part, measured in ((slice(0, n_body), 4.4e-7), (slice(n_body, None), 2.5e-5)):
        faces = np.all((two_part_body.faces >= (part.start or 0)) & (two_part_body.faces < (part.stop or 10**9)), axis=1)
        flux = sum(normals[f] @ mobility.density[two_part_body.faces[f]].mean(axis=0) for f in np.flatnonzero(faces))
        scale = np.abs(mobility.density).max() * np.linalg.norm(normals[faces], axis=1).sum()
        assert abs(flux) <= 2.5 * measured * scale


def test_a_mesh_through_the_wall_is_refused():
    with pytest.raises(ValueError, match="intersects the wall"):
        SingleLayer.assemble(icosphere(1, centre=(0.5, 0.0, 0.0)), wall=True)


def test_a_singular_system_is_refused():
    singular = np.array([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]])
    nearly = singular + np.diag([0.0, 1e-15, 0.0])
    for matrix in (singular, nearly):
        with pytest.raises(np.linalg.LinAlgError, match="singular"):
            solve_dense(matrix, np.ones(3))
    np.testing.assert_allclose(solve_dense(np.diag([2.0, 4.0]), np.ones(2)), [0.5, 0.25])


def test_a_large_system_is_solved_in_mixed_precision_to_the_double_lu_residual(monkeypatch):
    """From MIXED_PRECISION_SIZE unknowns the single-precision factor preconditions GMRES,
    with no double-precision LU, to the double-precision solution; a system whose
    single-precision factor is singular, or that is singular itself, goes to the
    double-precision LU."""
    rng = np.random.default_rng(7)
    size = 120
    matrix = np.eye(size) + 0.3 * rng.standard_normal((size, size)) / np.sqrt(size)
    rhs = rng.standard_normal((size, 6))
    exact = np.linalg.solve(matrix, rhs)
    monkeypatch.setattr(solve, "MIXED_PRECISION_SIZE", size)
    lu_solves = []
    monkeypatch.setattr(solve, "solve_lu", lambda *args: lu_solves.append(args) or np.linalg.solve(*args))
    mixed = solve_dense(matrix, rhs)
    assert not lu_solves
    np.testing.assert_allclose(mixed, exact, rtol=0.0, atol=1e-12 * np.abs(exact).max())
    np.testing.assert_allclose(solve_dense(matrix, rhs[:, 0]), exact[:, 0], rtol=0.0, atol=1e-12 * np.abs(exact).max())
    # two rows the same in single precision, 1e-9 apart in double
    close = matrix.copy()
    close[-1] = close[0] + 1e-9 * rng.standard_normal(size)
    np.testing.assert_allclose(solve_dense(close, rhs[:, 0]), np.linalg.solve(close, rhs[:, 0]), rtol=1e-6)
    assert len(lu_solves) == 1
    monkeypatch.undo()
    monkeypatch.setattr(solve, "MIXED_PRECISION_SIZE", size)
    singular = matrix.copy()
    singular[-1] = singular[0]
    with pytest.raises(np.linalg.LinAlgError, match="singular"):
        solve_dense(singular, rhs[:, 0])


def test_gmres_with_a_nearby_factor_solves_the_system():
    rng = np.random.default_rng(3)
    size = 60
    base = rng.standard_normal((size, size)) + 2 * np.sqrt(size) * np.eye(size)
    matrix = base + 0.3 * rng.standard_normal((size, 4)) @ rng.standard_normal((4, size))  # a low-rank change
    rhs = rng.standard_normal(size)
    exact = np.linalg.solve(matrix, rhs)
    np.testing.assert_allclose(solve_preconditioned(matrix, rhs, dense_factor(base)), exact, atol=1e-11)
    np.testing.assert_array_equal(solve_preconditioned(matrix, np.zeros(size), dense_factor(base)), np.zeros(size))


def test_gmres_from_a_guess_corrects_it_and_keeps_an_exact_one(monkeypatch):
    rng = np.random.default_rng(5)
    size = 60
    base = rng.standard_normal((size, size)) + 2 * np.sqrt(size) * np.eye(size)
    matrix = base + 0.3 * rng.standard_normal((size, 4)) @ rng.standard_normal((4, size))
    rhs = rng.standard_normal(size)
    exact = np.linalg.solve(matrix, rhs)
    factor = dense_factor(base)
    guess = exact + 1e-3 * rng.standard_normal(size)
    np.testing.assert_allclose(solve_preconditioned(matrix, rhs, factor, guess), exact, atol=1e-11)
    # a guess that already solves the system to the tolerance is returned without an iteration
    monkeypatch.setattr(solve.scipy.linalg, "lu_solve", None)
    kept = solve_preconditioned(matrix, matrix @ exact, factor, exact)
    np.testing.assert_array_equal(kept, exact)


def test_gmres_falls_back_to_a_fresh_lu(monkeypatch):
    """A factor too far from the system leaves GMRES short of the tolerance: the LU solve
    takes over, with its refusal of a singular system."""
    rng = np.random.default_rng(4)
    size = 80
    matrix = rng.standard_normal((size, size))
    rhs = rng.standard_normal(size)
    unrelated = dense_factor(rng.standard_normal((size, size)))
    monkeypatch.setattr(solve, "GMRES_MAX_ITERATIONS", 5)
    np.testing.assert_allclose(solve_preconditioned(matrix, rhs, unrelated), np.linalg.solve(matrix, rhs), rtol=1e-9)
    singular = matrix.copy()
    singular[-1] = singular[0]
    with pytest.raises(np.linalg.LinAlgError, match="singular"):
        solve_preconditioned(singular, rhs, unrelated)


def test_near_the_wall_gmres_converges_without_a_fresh_lu(monkeypatch):
    """The free-space factor of the phase state preconditions the near-wall solve well
    enough that no LU is needed, 0.05 above the wall (the point of the preconditioner)."""
    cell = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
    orientation = Rotation.from_rotvec([0.0, 0.0, 0.5 * np.pi]).as_matrix()
    x0 = np.array([0.05 - lab_mesh(cell, 0.0, np.zeros(3), orientation).vertices[:, 0].min(), 0.0, 0.0])
    instantaneous_velocity(cell, 0.0, x0=x0 + [2.0, 0.0, 0.0], orientation=orientation)  # builds the phase state

    def refused(matrix, rhs):
        raise AssertionError("GMRES fell back to a fresh LU")

    monkeypatch.setattr(solve, "solve_lu", refused)
    velocity, _ = instantaneous_velocity(cell, 0.0, x0=x0, orientation=orientation)
    assert np.all(np.isfinite(velocity))


def test_a_free_space_operator_placed_near_the_wall_is_the_blakelet_operator(two_part_body):
    """near_wall keeps the Stokeslet part and adds the wall image, rotated into the body
    frame: the lab-frame Blakelet operator of the placed surface, seen from that frame."""
    rotation = Rotation.from_rotvec([0.3, -1.1, 0.7]).as_matrix()
    placed = two_part_body.transformed(rotation, (0.9, 0.2, -0.1))
    near = SingleLayer.assemble(two_part_body, wall=False).near_wall(placed, rotation)
    lab = SingleLayer.assemble(placed, wall=True)
    in_body_frame = plus_rotated_blocks(np.zeros_like(lab.matrix), lab.matrix, np.ascontiguousarray(rotation.T))
    assert near.wall
    assert np.max(np.abs(near.matrix - in_body_frame)) <= 1e-13 * np.max(np.abs(lab.matrix))
    with pytest.raises(ValueError, match="intersects the wall"):
        SingleLayer.assemble(two_part_body, wall=False).near_wall(two_part_body.transformed(np.eye(3), (-0.4, 0, 0)),
                                                                  np.eye(3))


def test_the_cell_frame_solve_equals_the_lab_frame_solve():
    """instantaneous_velocity solves in the cell frame with the swimmer's phase state; the
    same problem posed on the lab-frame mesh gives the same motion."""
    cell = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
    t, x0 = 0.13, np.array([0.45, 0.1, -0.2])
    orientation = Rotation.from_rotvec([0.2, 0.4, 1.3]).as_matrix()
    force = WallForce(1e4)
    velocity, angular_velocity = instantaneous_velocity(cell, t, x0=x0, orientation=orientation, wall_force=force)
    mesh = lab_mesh(cell, t, x0, orientation)
    load = force.force_and_torque(mesh, x0)
    lab = solve_mobility(mesh, wall=True, centre=x0, deformation_velocity=cell.surface_velocity(t) @ orientation.T,
                         force=load[0], torque=load[1])
    scale = np.linalg.norm(lab.velocity)
    np.testing.assert_allclose(velocity, lab.velocity, atol=1e-10 * scale)
    np.testing.assert_allclose(angular_velocity, lab.angular_velocity, atol=1e-10 * np.linalg.norm(lab.angular_velocity))


def test_a_solve_started_from_a_nearby_solution_is_the_fresh_solve():
    cell = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
    t, x0 = 0.13, np.array([0.45, 0.1, -0.2])
    orientation = Rotation.from_rotvec([0.2, 0.4, 1.3]).as_matrix()
    force = WallForce(1e4)
    fresh = instantaneous_solve(cell, t, x0=x0, orientation=orientation, wall_force=force)
    nearby = instantaneous_solve(cell, t, x0=x0 + [0.01, 0.002, 0.0], wall_force=force,
                                 orientation=Rotation.from_rotvec([0.0, 0.0, 0.02]).as_matrix() @ orientation)
    started = instantaneous_solve(cell, t, x0=x0, orientation=orientation, wall_force=force, guess=nearby.mobility)
    np.testing.assert_allclose(started.velocity, fresh.velocity, atol=1e-10 * np.linalg.norm(fresh.velocity))
    np.testing.assert_allclose(started.angular_velocity, fresh.angular_velocity,
                               atol=1e-10 * np.linalg.norm(fresh.angular_velocity))


def test_a_configuration_met_once_is_solved_directly_as_a_phase_state_would():
    cell = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
    t, x0 = 0.21, np.array([0.45, 0.0, 0.1])
    orientation = Rotation.from_rotvec([0.2, 0.4, 1.3]).as_matrix()
    velocity, angular_velocity = instantaneous_velocity(cell, t, x0=x0, orientation=orientation)
    direct_velocity, direct_angular_velocity = single_use_velocity(cell, t, x0=x0, orientation=orientation)
    np.testing.assert_allclose(direct_velocity, velocity, atol=1e-10 * np.linalg.norm(velocity))
    np.testing.assert_allclose(direct_angular_velocity, angular_velocity, atol=1e-10 * np.linalg.norm(angular_velocity))


def test_phase_states_are_kept_within_their_memory_budget_other_swimmers_forgotten_first(monkeypatch):
    cell = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
    other = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=12))
    release_phase_states()
    first = phase_state(cell, 0.0)
    monkeypatch.setattr("leishsim.dynamics.velocity.PHASE_STATE_BYTES", 2.5 * first.nbytes)  # room for two
    elsewhere = phase_state(other, 0.0)
    second = phase_state(cell, 0.1)  # the other swimmer's state makes room
    assert phase_state(cell, 0.0) is first and phase_state(cell, 0.1) is second
    assert phase_state(other, 0.0) is not elsewhere  # forgotten, built anew
    np.testing.assert_array_equal(phase_state(other, 0.0).free_space.matrix, elsewhere.free_space.matrix)
    release_phase_states()


def test_a_run_whose_beat_meets_more_phases_than_fit_builds_fewer_states_than_it_meets(monkeypatch):
    """Phases met as a run meets them, each at two solves in a row, three a beat with room for
    two: after the first beat one or two are built a beat, where forgetting the least recently
    met would build all three every beat."""
    cell = VirtualPromastigote(Morphology(body_subdivisions=1, flagellum_bands=11))
    release_phase_states()
    first = phase_state(cell, 0.0)
    monkeypatch.setattr("leishsim.dynamics.velocity.PHASE_STATE_BYTES", 2.5 * first.nbytes)
    built = []
    build = velocity._build_phase_state
    monkeypatch.setattr("leishsim.dynamics.velocity._build_phase_state", lambda *a: built.append(a[1]) or build(*a))
    per_beat = []
    for _ in range(4):
        before = len(built)
        for t in (0.0, 0.0, 0.1, 0.1, 0.2, 0.2):
            phase_state(cell, t)
        per_beat.append(len(built) - before)
    assert per_beat[0] == 2 and all(1 <= n <= 2 for n in per_beat[1:]), per_beat
    release_phase_states()
