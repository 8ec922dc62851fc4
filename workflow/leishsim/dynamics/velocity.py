"""Instantaneous rigid velocity of a force- and torque-free swimmer, near a wall or not.

The solve is done in the cell frame. There the body is rigid and the flagellum's shape
depends on the beat phase alone, so everything about the swimmer's own surface, its
mesh, its surface velocity and its free-space single-layer operator, is a function of
the phase (:func:`phase_state`, kept for the phases met last, within a memory budget), and so is the
LU factorisation of its free-space mobility system. Only the wall image changes with the
position and orientation: each solve assembles the image part on the placed mesh and
adds it, rotated into the cell frame
(:meth:`~leishsim.stokes.solve.SingleLayer.near_wall`), and solves the system by GMRES
preconditioned with the free-space factor (:func:`~leishsim.stokes.solve.solve_preconditioned`):
about 5 iterations far from the wall, 15–20 at a gap of 0.05, each O(n²) where a fresh
LU is O(n³). A trajectory whose step divides
the beat period (:mod:`leishsim.dynamics.integrate`) and a phase plane evaluated at
fixed phases meet the same phases again and again, and build each of them once.
"""

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from leishsim.geometry import TriangleMesh
from leishsim.stokes.solve import SingleLayer, dense_factor, mobility_system, solve_mobility

#: bytes of phase states kept, at most (:func:`phase_state`). The study's cell's states are
#: about 16 MB each (the free-space matrix and its factors), so a run at T/80 halved once near
#: the wall (160 phases a beat) meets each of its phases again; a population cell of 120 bands
#: (about 115 MB a state) keeps about 55. Kept by count (48), the step checks' runs at T/40 and
#: T/80 built a state for nearly every solve.
PHASE_STATE_BYTES = 6 * 2**30


@dataclass(frozen=True)
class PhaseState:
    """The swimmer at one beat phase, cell frame.

    mesh : body and flagellum, merged (body vertices first)
    deformation_velocity : (n, 3) surface velocity relative to the cell frame
    free_space : the deflated free-space :class:`~leishsim.stokes.solve.SingleLayer` on ``mesh``
    free_space_factor : LU factors of the free-space mobility system about the origin (the
        flagellar base), which precondition every solve at this phase near the wall
    """

    mesh: TriangleMesh
    deformation_velocity: np.ndarray
    free_space: SingleLayer
    free_space_factor: tuple

    @property
    def nbytes(self):
        """Bytes of the state's (3n)² arrays, the free-space matrix and its LU factors (what
        else it holds grows as n, a few tenths of a per cent more for the study's cell)."""
        return self.free_space.matrix.nbytes + sum(factor.nbytes for factor in self.free_space_factor)


#: (swimmer, t, quadrature settings) -> PhaseState, the least recently met first
_kept_states = OrderedDict()


def phase_state(swimmer, t, quadrature=None):
    """The :class:`PhaseState` of ``swimmer`` at time t, kept within :data:`PHASE_STATE_BYTES`:
    a caller meets a phase again by asking for the same time within the beat (a float, so
    exactly the same one).

    Over the budget, the states of other swimmers (or quadratures) are forgotten first, the
    least recently met first; then the swimmer's own state met most recently before the one
    just built. A run meets its phases in the same cycle every beat, each at two solves in a
    row (a step's corrector and the next step's predictor). Forgetting the least recently met
    would forget each phase just before it comes round again, so that a run whose beat meets
    more phases than fit built every phase anew every beat; this way most of the cycle stays,
    a phase just built is kept for its second solve, and a beat builds about as many states as
    do not fit (a population cell of 187 bands on 8 points, 0.4 GB a state, keeps 15 of its 20
    phases).
    """
    owner = (swimmer, None if quadrature is None else tuple(sorted(quadrature.items())))
    key = (owner, float(t))
    state = _kept_states.get(key)
    if state is not None:
        _kept_states.move_to_end(key)
        return state
    state = _kept_states[key] = _build_phase_state(swimmer, float(t), quadrature)
    kept_bytes = sum(kept.nbytes for kept in _kept_states.values())
    while kept_bytes > PHASE_STATE_BYTES and len(_kept_states) > 1:
        others = [kept for kept in _kept_states if kept[0] != owner]  # the least recently met first
        kept_bytes -= _kept_states.pop(others[0] if others else list(_kept_states)[-2]).nbytes
    return state


def release_phase_states():
    """Forget every kept :class:`PhaseState`: a caller that will not meet these phases again
    (a refinement study moving to a finer mesh) frees their memory, and a benchmark
    times the first beat afresh."""
    _kept_states.clear()


def _build_phase_state(swimmer, t, quadrature):
    mesh = swimmer.mesh(t)
    free_space = SingleLayer.assemble(mesh, wall=False, quadrature=quadrature)
    state = PhaseState(mesh, swimmer.surface_velocity(t), free_space,
                       dense_factor(mobility_system(free_space, np.zeros(3))))
    for shared in (state.deformation_velocity, state.free_space.matrix, *state.free_space_factor):
        shared.setflags(write=False)  # every later solve reads them
    return state


def lab_mesh(swimmer, t, x0, orientation):
    """The swimmer's mesh at time t in the lab frame: x = x0 + Q x_cell."""
    return swimmer.mesh(t).transformed(np.asarray(orientation, dtype=float), np.asarray(x0, dtype=float))


def minimum_gap(mesh):
    """Lowest x̂1 of the mesh's vertices and edge midpoints: its gap to the wall x̂1 = 0."""
    lowest = mesh.vertices[:, 0].min()
    if mesh.edge_midpoints is not None:
        lowest = min(lowest, mesh.edge_midpoints[:, :, 0].min())
    return float(lowest)


@dataclass(frozen=True)
class Solve:
    """One instantaneous solve (:func:`instantaneous_solve`).

    velocity, angular_velocity : (3,) lab-frame U and Ω of the flagellar base
    mobility : its cell-frame :class:`~leishsim.stokes.solve.Mobility`
    """

    velocity: np.ndarray
    angular_velocity: np.ndarray
    mobility: object


def instantaneous_velocity(swimmer, t, *, x0, orientation, wall=True, wall_force=None, quadrature=None):
    """Lab-frame (U, Ω) of the flagellar base x0 of a free swimmer at time t.

    ``orientation`` is the rotation Q (3, 3) whose columns are the cell axes x1, x2, x3
    in lab coordinates. The surface moves with U + Ω × (x − x0) + Q u_def(x_cell, t);
    the hydrodynamic force and torque about x0 balance the repulsive ``wall_force``
    (a :class:`~leishsim.dynamics.wall_force.WallForce`) or vanish if it is None.
    With ``wall``, the no-slip wall is x̂1 = 0 and a configuration that reaches it
    is refused with a ValueError. Solved in the cell frame (module docstring), where
    x0 is the origin: U = Q U_cell, Ω = Q Ω_cell.
    """
    solve = instantaneous_solve(swimmer, t, x0=x0, orientation=orientation, wall=wall, wall_force=wall_force,
                                quadrature=quadrature)
    return solve.velocity, solve.angular_velocity


def single_use_velocity(swimmer, t, *, x0, orientation, quadrature=None):
    """:func:`instantaneous_velocity` near the wall, without a wall force, of a configuration
    met once: the Blakelet operator of the placed mesh solved directly
    (:func:`~leishsim.stokes.solve.solve_dense`, in mixed precision for the near-contact
    study's fine meshes), in the lab frame, and no phase state kept. A phase state's factor pays for itself only when the
    phase is met again; met once, it costs a factorisation as large and then GMRES
    iterations besides (a tenth of a phase's time on the near-contact study's 24 × 97
    flagellum at a gap of 0.007).
    """
    orientation = np.asarray(orientation, dtype=float)
    x0 = np.asarray(x0, dtype=float)
    mesh = lab_mesh(swimmer, t, x0, orientation)
    mobility = solve_mobility(mesh, wall=True, centre=x0, deformation_velocity=swimmer.surface_velocity(t) @ orientation.T,
                              quadrature=quadrature)
    return mobility.velocity, mobility.angular_velocity


def free_space_swimming_speed(swimmer, n_phases=8):
    """U = (1/n) Σ_k U₁(kT/n): the free-space swimming speed along the cell axis x1,
    beat-averaged over n equally spaced phases (simulation units; the pusher's is negative).

    Each phase is a fresh solve of the cell-frame mobility problem (base at the origin), and
    no phase state is kept: a mesh refinement study meets each mesh's phases once.
    """
    speeds = [solve_mobility(swimmer.mesh(t), wall=False, centre=np.zeros(3),
                             deformation_velocity=swimmer.surface_velocity(t)).velocity[0]
              for t in swimmer.period * np.arange(n_phases) / n_phases]
    return float(np.mean(speeds))


def instantaneous_solve(swimmer, t, *, x0, orientation, wall=True, wall_force=None, quadrature=None, guess=None):
    """:func:`instantaneous_velocity` at (t, x0, orientation), as a :class:`Solve`.

    ``guess``: the cell-frame :class:`~leishsim.stokes.solve.Mobility` of a solve nearby (a
    :class:`Solve`'s ``mobility``), from which GMRES starts: the same solution to its
    tolerance (:func:`~leishsim.stokes.solve.solve_preconditioned`), in fewer iterations.
    """
    orientation = np.asarray(orientation, dtype=float)
    x0 = np.asarray(x0, dtype=float)
    state = phase_state(swimmer, t, quadrature)
    placed = state.mesh.transformed(orientation, x0)
    if wall:
        gap = minimum_gap(placed)
        if gap <= 0.0:
            raise ValueError(
                f"the swimmer intersects the wall x̂1 = 0 at t = {t:g}: its lowest surface point is at "
                f"x̂1 = {gap:.6g} (x0 = {x0.tolist()})"
            )
    force = torque = None
    if wall_force is not None:
        if not wall:
            raise ValueError("a wall force needs the wall: pass wall=True")
        force, torque = (orientation.T @ load for load in wall_force.force_and_torque(placed, x0))
    layer = state.free_space.near_wall(placed, orientation, quadrature) if wall else state.free_space
    mobility = solve_mobility(state.mesh, wall=wall, centre=np.zeros(3), deformation_velocity=state.deformation_velocity,
                              force=force, torque=torque, layer=layer, factor=state.free_space_factor, guess=guess)
    return Solve(orientation @ mobility.velocity, orientation @ mobility.angular_velocity, mobility)
