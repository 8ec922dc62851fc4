"""The short-range repulsive surface force between the swimmer and the wall.

Force per unit area on the swimmer's surface at distance d from the wall x̂1 = 0
(Ishimoto & Gaffney 2016; Walker et al. 2019, eq. (5); the package conventions, README.md):

    f(d) = g e^{−d/l} / (1 − e^{−d/l}) x̂1 = g / (e^{d/l} − 1) x̂1,   l = 0.02,

pushing the surface into the fluid. The net force and torque are integrated over the
curved elements. The force varies over l, less than an element (≈ 0.05), so an element
that comes within ``cutoff`` ranges of the wall is integrated with a composite
degree-5 rule on 4^k equal parts, k chosen so that each part spans at most l/2 in
height; farther elements feel less than e^{−cutoff} of the force at one range and are
left out.
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from leishsim.stokes.surface_integrals import composite_rule, element_geometry, element_point

MAX_LEVEL = 6


@dataclass(frozen=True)
class WallForce:
    """Strength g and range l of the repulsive force, neglected beyond ``cutoff`` ranges."""

    strength: float
    range: float = 0.02
    cutoff: float = 14.0  # e^{−14} ≈ 8e-7

    def __post_init__(self):
        if not self.strength >= 0 or not self.range > 0:
            raise ValueError(f"WallForce needs strength ≥ 0 and range > 0, got {self.strength}, {self.range}")

    @property
    def reach(self):
        """The height cutoff × range at or above which the force is exactly zero: an element
        whose nodes all lie there is left out."""
        return self.cutoff * self.range

    def density(self, distance):
        """Force per area along x̂1 at distance d > 0 from the wall, g / (e^{d/l} − 1)."""
        return self.strength / np.expm1(np.asarray(distance, dtype=float) / self.range)

    def force_and_torque(self, mesh, centre):
        """Net force and torque about ``centre`` on the swimmer's surface, lab frame: (3,), (3,)."""
        geometry = element_geometry(mesh)
        heights = geometry[:, :, 0]
        if heights.min() <= 0:  # at a node; the quadrature points below catch an element that dips between them
            raise ValueError("the swimmer's surface touches the wall, where the repulsive force is unbounded")
        near = np.flatnonzero(heights.min(axis=1) < self.reach)
        spreads = np.ptp(heights[near], axis=1)
        levels = np.clip(np.ceil(np.log2(np.maximum(2.0 * spreads / self.range, 1.0))), 0, MAX_LEVEL).astype(int)
        force, torque = np.zeros(3), np.zeros(3)
        centre = np.asarray(centre, dtype=float)
        for level in np.unique(levels):  # the elements that share a rule, together
            normal, lateral_2, lateral_3, lowest = _load_on_elements(
                np.ascontiguousarray(geometry[near[levels == level]]), *composite_rule(level), self.strength,
                self.range, centre[1], centre[2])
            if lowest <= 0:
                raise ValueError("the swimmer's surface touches the wall, where the repulsive force is unbounded")
            # (y − c) × x̂1 = (0, r3, −r2)
            force[0] += normal
            torque += [0.0, lateral_3, -lateral_2]
        return force, torque


@njit(cache=True, fastmath=False, error_model="numpy")
def _load_on_elements(geometry, bary, weights, strength, range_, centre_2, centre_3):
    """Σ p, Σ p (y₂ − c₂), Σ p (y₃ − c₃) and the lowest height y₁ over the rule's points on the
    elements ``geometry`` (k, 6, 3), p = ½ w J g / (e^{y₁/l} − 1) the force of each point (the
    law of :meth:`WallForce.density`): one pass, where array expressions made temporaries of
    every point's arrays (a call 2.4 ms against 3.8 ms on the pusher 0.03 from the wall, 2026-12-24)."""
    normal = lateral_2 = lateral_3 = 0.0
    lowest = np.inf
    for e in range(geometry.shape[0]):
        for q in range(weights.shape[0]):
            y1, y2, y3, jac = element_point(geometry[e], bary[q, 1], bary[q, 2])
            lowest = min(lowest, y1)
            pressure = 0.5 * weights[q] * jac * strength / math.expm1(y1 / range_)
            normal += pressure
            lateral_2 += (y2 - centre_2) * pressure
            lateral_3 += (y3 - centre_3) * pressure
    return normal, lateral_2, lateral_3, lowest
