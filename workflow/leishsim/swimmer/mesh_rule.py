"""A measured cell's own mesh: which cells can be simulated, and how finely.

The flagellum's mesh follows the cell (:class:`MeshRule`). The tightest bend of the beat
x2 = A[sin(kξ + φ) − sin φ] is at its crests, radius ρ = 1/(A k²), k = 2π/λ. Cells
differ far more in ρ than the study's cell (ρ = 2.4 µm): the study's measured mean beat
has ρ = 0.25 µm, under twice the flagellum's radius. So

- the flagellum is first cut into ``max(min_bands, ⌈L_f / (band_length_per_bend_radius · ρ)⌉)``
  bands, so that a band is a fixed fraction of the tightest bend (and never coarser than
  the study's mesh);
- the bands are then refined by factors of 1.25 (:data:`BAND_REFINEMENT`) until the
  free-space swimming speed U, beat-averaged over ``speed_phases`` phases, changes by at most
  ``swimming_speed_tolerance`` (of the finer mesh's U) from one mesh to the next, and the
  coarser of the two is used (the finer is built only for this check, and may have more than
  ``max_bands`` bands). The error of U falls about as the third power of the band (order
  2.8–3.2 measured), so the mesh used is within about 2.2 times the tolerance of the
  converged U;
- the flagellar base gap is the smallest of ``base_gaps`` that keeps every flagellum
  vertex outside the body over a beat (a steep beat leaves the base close to the
  anterior pole);
- a cell is not simulated, with the reason (:class:`NotSimulated`), where ρ is below
  ``min_bend_radius_per_flagellum_radius`` flagellum radii (below one radius the flagellum
  would fold through itself; close above it the tube's inner sides, 2(ρ − r) apart across a
  crest, are not resolved), where no base gap clears the body, or where the mesh would need
  more than ``max_bands`` bands.

The rule's defaults come from the convergence of the free-space swimming speed and of a
beat-averaged near-wall rate with the bands (``tests/benchmarks/measured_mesh.py``, quoted
in the README's population section): at ρ = 1.2 flagellum radii a band of 0.75 ρ is within
1 % of a mesh with four times the bands, while at 1.1 radii the bands do not converge
(the error grows from 242 to 484 bands). The speed check is what holds cells whose error
at 0.75 ρ is larger: a slow swimmer of short wavelength near the limit (ρ = 1.21 radii,
λ = 2.6 µm, U 2.5 % of the wave speed) is 3.5 % off at 0.75 ρ, and the check refines it.
"""

import math
from dataclasses import asdict, dataclass

import numpy as np

from leishsim.dynamics.velocity import free_space_swimming_speed
from leishsim.swimmer.measured import LENGTH_UNIT_UM, NotSimulated
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

#: the factor by which the speed check refines the bands (module docstring)
BAND_REFINEMENT = 1.25


@dataclass(frozen=True)
class MeshRule:
    """How a measured cell's flagellum is meshed, and where the mapping stops (module docstring).

    Lengths in the simulation's units. ``points_per_band``, ``cap_rings`` and the body's
    ``body_subdivisions`` are the study's production mesh; ``min_bands`` its 25 bands.
    ``swimming_speed_tolerance``: the relative change of U between meshes at which the bands
    stop being refined; None builds the first mesh unchecked (tests, the quick run).
    """

    band_length_per_bend_radius: float = 0.75
    swimming_speed_tolerance: float | None = 0.004
    speed_phases: int = 8
    min_bend_radius_per_flagellum_radius: float = 1.2
    min_bands: int = 25
    max_bands: int = 200
    base_gaps: tuple = (0.01, 0.02, 0.03, 0.04, 0.05)
    clearance_phases: int = 32
    points_per_band: int = 6
    cap_rings: int = 1
    body_subdivisions: int = 2

    def as_dict(self):
        return asdict(self)

    @classmethod
    def from_config(cls, settings, swimmer):
        """From the config's ``population_runs: mesh:`` section (a dict; lists become tuples)
        and its ``swimmer`` section, whose mesh (bands as the fewest, points per band, cap
        rings, body subdivisions) every measured cell starts from."""
        return cls(**{key: tuple(value) if isinstance(value, list) else value for key, value in settings.items()},
                   min_bands=swimmer["flagellum_bands"], points_per_band=swimmer["flagellum_points_per_band"],
                   cap_rings=swimmer["flagellum_cap_rings"], body_subdivisions=swimmer["body_subdivisions"])

    def bands(self, cell):
        """Flagellum bands for ``cell`` (a :class:`~leishsim.swimmer.measured.MeasuredCell`), or
        NotSimulated."""
        radius_um = cell.flagellum_width_um / 2.0
        if cell.bend_radius_um < self.min_bend_radius_per_flagellum_radius * radius_um:
            why = ("the flagellum would fold through itself" if cell.bend_radius_um < radius_um
                   else "the least the mesh is validated for")
            raise NotSimulated(f"the beat bends the flagellum to a radius of {cell.bend_radius_um:.3g} µm, "
                               f"below {self.min_bend_radius_per_flagellum_radius:g} × its radius "
                               f"({radius_um:g} µm): {why}")
        bands = max(self.min_bands, math.ceil(cell.flagellum_length_um
                                              / (self.band_length_per_bend_radius * cell.bend_radius_um)))
        if bands > self.max_bands:
            raise NotSimulated(f"the flagellum would need {bands} mesh bands (a band of "
                               f"{self.band_length_per_bend_radius:g} × the bend radius "
                               f"{cell.bend_radius_um:.3g} µm), more than max_bands = {self.max_bands}")
        return bands


def body_clearance(swimmer, phases):
    """The smallest ellipsoid function ((x1 + a)/a)² + (x2/b)² + (x3/b)² of the body (semi-axes
    a, b, centre (−a, 0, 0)) over the flagellum's vertices at the given phases: > 1 outside."""
    a = swimmer.morphology.body_length / 2.0
    b = swimmer.morphology.body_diameter / 2.0
    lowest = math.inf
    for phase in phases:
        x = swimmer.flagellum(phase).vertices
        lowest = min(lowest, float(np.min(((x[:, 0] + a) / a) ** 2 + (x[:, 1] / b) ** 2 + (x[:, 2] / b) ** 2)))
    return lowest


def measured_promastigote(cell, rule=MeshRule()):
    """The virtual promastigote of a :class:`~leishsim.swimmer.measured.MeasuredCell` by ``rule``
    (a :class:`MeshRule`), its bands refined until its free-space swimming speed has converged
    (module docstring); NotSimulated, with the reason, for a cell outside the rule's range."""
    bands = rule.bands(cell)
    swimmer = _clearing_promastigote(cell, rule, bands)
    if rule.swimming_speed_tolerance is None:
        return swimmer
    speed = free_space_swimming_speed(swimmer, rule.speed_phases)
    while True:
        finer = _clearing_promastigote(cell, rule, math.ceil(BAND_REFINEMENT * bands))
        finer_speed = free_space_swimming_speed(finer, rule.speed_phases)
        change = abs(finer_speed - speed) / abs(finer_speed)
        if change <= rule.swimming_speed_tolerance:
            return swimmer
        if finer.morphology.flagellum_bands > rule.max_bands:
            raise NotSimulated(f"the flagellum would need more than max_bands = {rule.max_bands} bands: its "
                               f"free-space swimming speed still changes by {change:.2%} "
                               f"from {bands} to {finer.morphology.flagellum_bands} bands (tolerance "
                               f"{rule.swimming_speed_tolerance:.2%})")
        bands = finer.morphology.flagellum_bands
        swimmer, speed = finer, finer_speed


def _clearing_promastigote(cell, rule, bands):
    """The cell on ``bands`` flagellum bands with the smallest base gap that clears the body."""
    beat = cell.beat()
    phases = 2.0 * math.pi * np.arange(rule.clearance_phases) / rule.clearance_phases
    for gap in rule.base_gaps:
        morphology = Morphology(
            body_length=cell.body_length_um / LENGTH_UNIT_UM, body_diameter=cell.body_width_um / LENGTH_UNIT_UM,
            flagellum_length=cell.flagellum_length_um / LENGTH_UNIT_UM,
            flagellum_diameter=cell.flagellum_width_um / LENGTH_UNIT_UM, flagellum_base_gap=gap,
            body_subdivisions=rule.body_subdivisions, flagellum_points_per_band=rule.points_per_band,
            flagellum_bands=bands, flagellum_cap_rings=rule.cap_rings)
        swimmer = VirtualPromastigote(morphology, beat)
        if body_clearance(swimmer, phases) > 1.0:
            return swimmer
    raise NotSimulated(f"the flagellum enters the body over a beat for every base gap up to "
                       f"{max(rule.base_gaps) * LENGTH_UNIT_UM:g} µm")
