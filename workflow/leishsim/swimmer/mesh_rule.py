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
  ``max_bands`` bands). The error of U falls about as the third power of the mesh size or faster
  (observed orders 3.4 and 4.0 at 1.1 and 1.13 radii), so the mesh used is within about twice the
  tolerance of the converged U;
- every mesh keeps its elements no longer around the tube than ``max_element_aspect`` times
  their length along it: the points per ring P start at the swimmer's ``points_per_band`` and
  are raised in steps of two while the spacing around a ring, 2πr/P, exceeds
  ``max_element_aspect`` band lengths L_f/n (:meth:`MeshRule.ring_points`). Refining the bands
  alone, at six points around, turns the elements into slivers, and the solution then drifts
  instead of converging: a tube about one sine wave with ρ = 1.1 r changes its drag by 3e-5,
  1.2e-4 and 1e-3 over three doublings of the bands, at an aspect of 1.3 to 10, while with
  twice the points around it changes by 1.2e-5 (``tests/benchmarks/sliver_drift.py``); a
  measured cell at 1.1 radii changed its U by 2.2 % from 242 to 484 bands (aspect 2.6 to 5.1);
- the flagellar base gap is the smallest of ``base_gaps`` that keeps every flagellum
  vertex outside the body over a beat (a steep beat leaves the base close to the
  anterior pole);
- a cell is not simulated, with the reason (:class:`NotSimulated`), where ρ is below
  ``min_bend_radius_per_flagellum_radius`` flagellum radii (below one radius the flagellum
  would fold through itself; close above it, where the tube's inner sides are 2(ρ − r) apart
  across a crest, the mesh is not validated), where no base gap clears the body, or where the
  mesh would need more than ``max_bands`` bands.

The rule's defaults come from the convergence of the free-space swimming speed and of a
beat-averaged near-wall rate (``tests/benchmarks/measured_mesh.py``, quoted in the README's
population section), on the rule's mesh and two finer ones refined in both directions (the
bands and the points per ring together, the elements' shape kept), against the Richardson
extrapolation of the three: at ρ = 1.1 flagellum radii (λ = 3.5 µm) the rule's mesh, 190
bands on 8 points per ring, is within 0.35 % in U, 0.36 % in ḣ and 0.19 % in θ̇ of the
extrapolated limit (observed orders 3.4–4.0). The speed check is what holds the cells whose
error at 0.75 ρ is larger, slow swimmers with short waves: the 1.1-radius cell's 121 bands of
0.75 ρ are 1.3 % off in U, and the check refines them.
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
    ``max_element_aspect``: the most a ring's vertex spacing 2πr/P may be, in band lengths L_f/n.
    """

    band_length_per_bend_radius: float = 0.75
    swimming_speed_tolerance: float | None = 0.004
    speed_phases: int = 8
    max_element_aspect: float = 2.0
    min_bend_radius_per_flagellum_radius: float = 1.1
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

    def ring_points(self, cell, bands):
        """Points per ring P of ``cell``'s flagellum on ``bands`` bands: ``points_per_band``, or the
        least even number for which 2πr/P ≤ ``max_element_aspect`` · L_f/bands, if that is more."""
        radius_um = cell.flagellum_width_um / 2.0
        around = math.pi * radius_um * bands / (self.max_element_aspect * cell.flagellum_length_um)
        return max(self.points_per_band, 2 * math.ceil(around))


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
            body_subdivisions=rule.body_subdivisions, flagellum_points_per_band=rule.ring_points(cell, bands),
            flagellum_bands=bands, flagellum_cap_rings=rule.cap_rings)
        swimmer = VirtualPromastigote(morphology, beat)
        if body_clearance(swimmer, phases) > 1.0:
            return swimmer
    raise NotSimulated(f"the flagellum enters the body over a beat for every base gap up to "
                       f"{max(rule.base_gaps) * LENGTH_UNIT_UM:g} µm")
