"""The planar single-sine flagellar beat of the virtual promastigote, arclength conserved.

Cell frame (the package conventions, README.md) and Walker et al. (2019), eq. (6):
for ξ ∈ [0, ξ*(t)]

    x1 = ξ,   x2 = A [sin(kξ + φ(t)) − sin φ(t)],   x3 = 0,   k = 2π/λ,

with the phase φ(t) = +2πft for the puller (a wave travelling from tip to base) and
φ(t) = −2πft for the pusher (the wave reversed). ξ*(t) makes the arclength

    s(ξ, φ) = ∫_0^ξ √(1 + (A k cos(kξ' + φ))²) dξ'

equal to the flagellum length. Defaults: A = 0.18, λ = 1.3, f = 2.8 (28 Hz), in units
of 10 µm and 0.1 s. The shape depends on t only through φ, so a pusher at t has
exactly the shape of the puller at −t.
"""

import math
from dataclasses import asdict, dataclass

import numpy as np

MODES = ("puller", "pusher")

# composite Gauss–Legendre for s(ξ): the integrand is analytic, so 8 panels of 16
# points reach round-off for the study's beat (kA ≈ 0.87)
_PANELS = 8
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(16)
_NEWTON_ITERATIONS = 50


def reduced_phase(phase):
    """φ reduced to [−π, π]: the shape is 2π-periodic in φ, and sin(kξ + φ) of a phase of
    many beats carries a round-off of ε|φ| that would stall Newton's iteration."""
    return math.remainder(float(phase), 2.0 * math.pi)


@dataclass(frozen=True)
class Beat:
    """Amplitude, wavelength, frequency and direction of the flagellar wave."""

    amplitude: float = 0.18
    wavelength: float = 1.3
    frequency: float = 2.8
    mode: str = "puller"

    def __post_init__(self):
        for name in ("wavelength", "frequency"):
            if not getattr(self, name) > 0:
                raise ValueError(f"Beat.{name} must be positive, got {getattr(self, name)!r}")
        if not self.amplitude > 0:
            raise ValueError(f"Beat.amplitude must be positive, got {self.amplitude!r}: a beat without "
                             "amplitude leaves the flagellum straight and still, and the cell does not swim")
        if self.mode not in MODES:
            raise ValueError(f"Beat.mode must be one of {MODES}, got {self.mode!r}")

    def as_dict(self):
        return asdict(self)

    @property
    def wavenumber(self):
        return 2.0 * math.pi / self.wavelength

    @property
    def phase_rate(self):
        """dφ/dt: +2πf for the puller, −2πf for the pusher."""
        sign = 1.0 if self.mode == "puller" else -1.0
        return sign * 2.0 * math.pi * self.frequency

    def phase(self, t):
        """φ(t) = ±2πf t (exact negation between the modes: see the module docstring)."""
        return self.phase_rate * t

    def shape(self, xi, phase):
        """Centreline points (…, 3) at parameters ξ (…) for the phase φ."""
        phase = reduced_phase(phase)
        xi = np.asarray(xi, dtype=float)
        x2 = self.amplitude * (np.sin(self.wavenumber * xi + phase) - math.sin(phase))
        return np.stack([xi, x2, np.zeros_like(xi)], axis=-1)

    def _speed(self, xi, phase):
        """|∂x/∂ξ| = √(1 + (A k cos(kξ + φ))²)."""
        slope = self.amplitude * self.wavenumber * np.cos(self.wavenumber * xi + phase)
        return np.sqrt(1.0 + slope * slope)

    def arclength(self, xi, phase):
        """s(ξ, φ) for a scalar ξ ≥ 0, by composite Gauss–Legendre quadrature."""
        phase = reduced_phase(phase)
        edges = np.linspace(0.0, float(xi), _PANELS + 1)
        half = 0.5 * np.diff(edges)
        nodes = (edges[:-1] + half)[:, None] + half[:, None] * _NODES
        return float(np.sum(half[:, None] * _WEIGHTS * self._speed(nodes, phase)))

    def parameter_at(self, arclength, phase):
        """ξ with s(ξ, φ) = ``arclength``, by Newton's method to round-off (|Δξ| ≤ 4 ε ξ)."""
        phase = reduced_phase(phase)
        xi = float(arclength)  # s ≥ ξ, so Newton from above converges monotonically
        for _ in range(_NEWTON_ITERATIONS):
            step = (self.arclength(xi, phase) - arclength) / float(self._speed(xi, phase))
            xi -= step
            if abs(step) <= 4.0 * np.finfo(float).eps * max(xi, 1.0):
                return xi
        raise RuntimeError(f"arclength inversion did not converge for s = {arclength}, φ = {phase}")
