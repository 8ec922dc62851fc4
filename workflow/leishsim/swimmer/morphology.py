"""Shape and surface mesh of the virtual promastigote, in the cell frame.

Cell frame (the package conventions, README.md): origin at the flagellar base x0; x1 along the axis from
the body centroid to x0; beat plane x1x2. The body is a prolate ellipsoid of length
``body_length`` and diameter ``body_diameter`` whose anterior pole is at x0, so its
centre is at (−body_length/2, 0, 0). The flagellum is a capped tube of diameter
``flagellum_diameter`` around a centreline of arclength ``flagellum_length`` that
starts at x0; the tube covers the centreline from arclength ``flagellum_base_gap``
to its tip, so that the two surfaces never touch. Lengths in units of 10 µm; the
defaults are the cell of Walker et al. (2019), §2.4 and Appendix B.
"""

from dataclasses import asdict, dataclass

import numpy as np

from leishsim.geometry import capped_tube, ellipsoid


@dataclass(frozen=True)
class Morphology:
    """Geometry and mesh resolution of a virtual promastigote.

    Defaults: body 1.1 × 0.35 meshed with 320 triangles (2 subdivisions), flagellum
    1.3 long and 0.03 wide meshed with 2·6·(25 + 2·1) = 324 triangles.
    """

    body_length: float = 1.1
    body_diameter: float = 0.35
    flagellum_length: float = 1.3
    flagellum_diameter: float = 0.03
    flagellum_base_gap: float = 0.01
    body_subdivisions: int = 2
    flagellum_points_per_band: int = 6
    flagellum_bands: int = 25
    flagellum_cap_rings: int = 1

    def __post_init__(self):
        for name in ("body_length", "body_diameter", "flagellum_length", "flagellum_diameter"):
            if not getattr(self, name) > 0:
                raise ValueError(f"Morphology.{name} must be positive, got {getattr(self, name)!r}")
        if self.flagellum_base_gap < 0:
            raise ValueError(f"Morphology.flagellum_base_gap must be ≥ 0, got {self.flagellum_base_gap!r}")
        if self.flagellum_length - self.flagellum_base_gap <= self.flagellum_diameter:
            raise ValueError("Morphology: flagellum_length − flagellum_base_gap must exceed flagellum_diameter")

    def as_dict(self):
        return asdict(self)

    def with_body_scaled(self, factor):
        """The same cell with the body's length and diameter multiplied by ``factor``
        (aspect ratio kept; its volume changes by factor³)."""
        return Morphology(**{**self.as_dict(), "body_length": self.body_length * factor,
                             "body_diameter": self.body_diameter * factor})

    def body_mesh(self):
        """Surface mesh of the body in the cell frame (20·4^body_subdivisions triangles)."""
        a = self.body_length / 2
        b = self.body_diameter / 2
        return ellipsoid((a, b, b), self.body_subdivisions, centre=(-a, 0.0, 0.0))

    def straight_centreline(self, samples=2):
        """Meshed part of the undeformed flagellar centreline: along x1 from the base
        gap to the tip, points (samples, 3)."""
        centreline = np.zeros((samples, 3))
        centreline[:, 0] = np.linspace(self.flagellum_base_gap, self.flagellum_length, samples)
        return centreline

    def flagellum_mesh(self, centreline=None):
        """Surface mesh of the flagellum around the meshed part of its centreline.

        ``centreline``: points (k, 3) from the base gap to the tip (default: straight,
        :meth:`straight_centreline`); 2·points_per_band·(bands + 2·cap_rings) triangles.
        """
        if centreline is None:
            centreline = self.straight_centreline()
        return capped_tube(
            np.asarray(centreline, dtype=float),
            self.flagellum_diameter / 2,
            n_bands=self.flagellum_bands,
            points_per_band=self.flagellum_points_per_band,
            cap_rings=self.flagellum_cap_rings,
        )
