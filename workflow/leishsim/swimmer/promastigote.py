"""The virtual promastigote: its surface mesh and surface velocity at any time, cell frame.

The body is rigid in the cell frame; the flagellum is the capped tube of
:class:`~leishsim.swimmer.morphology.Morphology` around the beating centreline of
:class:`~leishsim.swimmer.beat.Beat`. Vertices sit at fixed arclength and fixed
angle about the centreline, so each vertex is a material point and its velocity is
the time derivative of its position, taken by central differences in the phase.
"""

import math
from dataclasses import dataclass, field
from functools import cached_property, lru_cache

import numpy as np

from leishsim.geometry import merge
from leishsim.swimmer.beat import Beat
from leishsim.swimmer.morphology import Morphology

#: centreline samples handed to the tube's spline: the spline's tangent, which orients
#: the cross-sections, is accurate to O(Δξ³), so 1025 samples keep the vertex velocities
#: within 6e-8 (relative) of the analytic derivative (257 samples: 7e-7)
CENTRELINE_SAMPLES = 1025

# Central differences in the phase: truncation (h²/6)|x'''| against round-off ε|x|/h
# is smallest near h = (3ε)^(1/3) for a sinusoid of unit phase scale (Nocedal &
# Wright 2006, §8.1).
PHASE_STEP = (3.0 * np.finfo(float).eps) ** (1.0 / 3.0)


@dataclass(frozen=True)
class VirtualPromastigote:
    """A swimmer of the study: ``morphology`` (shape and mesh resolution) and ``beat``.

    Defaults are the paper's cell: body 1.1 × 0.35 (320 triangles), flagellum 1.3 × 0.03
    (324 triangles), beat A = 0.18, λ = 1.3, f = 2.8, puller.
    """

    morphology: Morphology = field(default_factory=Morphology)
    beat: Beat = field(default_factory=Beat)

    @classmethod
    def from_config(cls, swimmer, beat):
        """From the workflow's ``swimmer`` and ``beat`` config sections (dicts)."""
        return cls(Morphology(**swimmer), Beat(**beat))

    def with_mode(self, mode):
        """The same cell with the beat's wave running the other way (``"pusher"``/``"puller"``)."""
        return VirtualPromastigote(self.morphology, Beat(**{**self.beat.as_dict(), "mode": mode}))

    @cached_property
    def body(self):
        """Body mesh, cell frame (rigid, built once)."""
        return self.morphology.body_mesh()

    @property
    def period(self):
        return 1.0 / self.beat.frequency

    def tip_parameter(self, phase):
        """ξ*(φ): the centreline parameter of the distal tip."""
        return self.beat.parameter_at(self.morphology.flagellum_length, phase)

    def centreline(self, phase, samples=CENTRELINE_SAMPLES):
        """Meshed part of the centreline at phase φ: from arclength ``flagellum_base_gap``
        to the tip, sampled uniformly in ξ, shape (samples, 3)."""
        start = self.beat.parameter_at(self.morphology.flagellum_base_gap, phase)
        return self.beat.shape(np.linspace(start, self.tip_parameter(phase), samples), phase)

    def flagellum(self, phase):
        """Flagellum mesh at phase φ, cell frame. The meshes of the last phases are kept
        (meshes are immutable, 35 kB for the study's cell): a time step asks for the same
        phase several times, for the gap to the wall, the mesh of the solve and the surface
        velocity, and a trajectory meets the phases of its steps again in every beat."""
        return _flagellum_mesh(self, float(phase))

    def lowest_points(self, times, orientations, samples=CENTRELINE_SAMPLES):
        """Lab x̂1 of the cell's lowest surface point at each time of ``times`` (n,) in each
        orientation Q of ``orientations`` (3, 3) or (m, 3, 3), the base at the origin: shape
        (n,) or (m, n). No mesh is built.

        The body ellipsoid's exactly: (Q c)₁ − √(Σ_j (Q_1j a_j)²) for its centre c and
        semi-axes a. The flagellum's: the minimum over ``samples`` points of its meshed
        centreline, equally spaced in ξ, of x̂1 − r √(1 − τ₁²), the lowest point of the tube's
        circle of radius r about the unit tangent τ ∝ Q (1, ∂x2/∂ξ, 0): exact along the tube,
        and below the end caps by less than r/2. A mesh's vertices lie on these surfaces, so
        its lowest point is at or above this one (by up to 0.007 for the paper's cell, most of
        it at the caps), but for the sampling of the minimum: (Δξ)² A k²/8, 1e-6 at the
        paper's beat and 1025 samples.
        """
        rows = np.asarray(orientations, dtype=float)[..., 0, :]  # x̂1 · Q: the first row
        single = rows.ndim == 1
        rows = np.atleast_2d(rows)[:, None, None, :]  # (m, 1, 1, 3)
        morphology, beat = self.morphology, self.beat
        a, b = morphology.body_length / 2, morphology.body_diameter / 2
        body = -a * rows[:, 0, 0, 0] - np.sqrt((a * rows[:, 0, 0, 0]) ** 2
                                               + b * b * (rows[:, 0, 0, 1] ** 2 + rows[:, 0, 0, 2] ** 2))
        phases = beat.phase(np.atleast_1d(np.asarray(times, dtype=float)))[:, None]
        start = beat.parameter_at(morphology.flagellum_base_gap, phases)
        xi = start + (beat.parameter_at(morphology.flagellum_length, phases) - start) * np.linspace(0.0, 1.0, samples)
        heights = xi * rows[..., 0] + beat.displacement(xi, phases) * rows[..., 1]  # (m, n, samples)
        slope = beat.slope(xi, phases)
        tangent_x1 = (rows[..., 0] + slope * rows[..., 1]) / np.sqrt(1.0 + slope * slope)
        radius = morphology.flagellum_diameter / 2
        flagellum = np.min(heights - radius * np.sqrt(np.clip(1.0 - tangent_x1**2, 0.0, 1.0)), axis=2)
        lowest = np.minimum(body[:, None], flagellum)
        return lowest[0] if single else lowest

    def mesh(self, t):
        """Body and flagellum at time t, merged, cell frame (body vertices first)."""
        return merge(self.body, self.flagellum(self.beat.phase(t)))

    def surface_velocity(self, t):
        """Velocity of every vertex of :meth:`mesh` relative to the cell frame, (n, 3).

        Zero on the body; on the flagellum dx/dt = (dφ/dt) (x(φ + h) − x(φ − h)) / 2h.
        """
        phase = self.beat.phase(t)
        ahead = self.flagellum(phase + PHASE_STEP).vertices
        behind = self.flagellum(phase - PHASE_STEP).vertices
        flagellum = (ahead - behind) * (self.beat.phase_rate / (2.0 * PHASE_STEP))
        return np.vstack([np.zeros((self.n_body_vertices, 3)), flagellum])

    @property
    def n_body_vertices(self):
        return len(self.body.vertices)

    def beat_phase(self, t):
        """Fraction of the beat cycle at time t, in [0, 1)."""
        return math.fmod(self.beat.frequency * t, 1.0) % 1.0


#: a beat's worth of phases near the wall (up to about 60 steps) with the two neighbours of
#: each that the surface velocity takes
FLAGELLUM_MESHES_KEPT = 192


@lru_cache(maxsize=FLAGELLUM_MESHES_KEPT)
def _flagellum_mesh(swimmer, phase):
    return swimmer.morphology.flagellum_mesh(swimmer.centreline(phase))
