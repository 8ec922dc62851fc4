"""The planar single-sine flagellar beat, arclength conserved: one model for the virtual
promastigote, the synthetic videos and the tracker's fitted waveform.

Cell frame (the package conventions, README.md) and Walker et al. (2019), eq. (6):
for ξ ∈ [0, ξ*(t)]

    x1 = ξ,   x2 = A [sin(kξ + φ(t)) − sin φ(t)],   x3 = 0,   k = 2π/λ,

with the phase φ(t) = +2πft for the puller (a wave travelling from tip to base) and
φ(t) = −2πft for the pusher (the wave reversed). ξ*(t) makes the arclength

    s(ξ, φ) = ∫_0^ξ √(1 + (A k cos(kξ' + φ))²) dξ'
            = √(1 + a²)/k · [E(kξ + φ | q) − E(φ | q)],   a = Ak,   q = a²/(1 + a²),

E(· | q) the incomplete elliptic integral of the second kind (Abramowitz & Stegun 1964,
17.2.8 with cos² = 1 − sin²), equal to the flagellum length.

Units are the caller's: lengths in any one unit, the frequency per unit time. The
simulation uses 10 µm and 0.1 s (defaults A = 0.18, λ = 1.3, f = 2.8, i.e. 28 Hz), the
videos µm and s. Every method broadcasts its arguments (ξ, φ, s arrays of any
compatible shapes). The shape depends on t only through φ, so a pusher at t has
exactly the shape of the puller at −t.
"""

import math
from dataclasses import asdict, dataclass

import numpy as np
from scipy.special import ellipe, ellipeinc

MODES = ("puller", "pusher")

_NEWTON_ITERATIONS = 100
# |Δξ| at which the inversion has converged, relative to max(ξ, λ): a few rounding errors
_PARAMETER_TOLERANCE = 8.0 * np.finfo(float).eps


def reduced_phase(phase):
    """φ reduced to [−π, π] (arrays elementwise, odd in φ): the shape is 2π-periodic in φ,
    and sin(kξ + φ) of a phase of many beats carries a round-off of ε|φ| that would stall
    the inversion of s(ξ, φ)."""
    phase = np.asarray(phase, dtype=float)
    return phase - 2.0 * math.pi * np.round(phase / (2.0 * math.pi))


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
    def bend_radius(self):
        """ρ = 1/(A k²), the radius of the tightest bend of the wave (at its crests), in the
        beat's length unit: the curvature of x2 = A sin(kξ + φ) is A k² where x2'' peaks
        and its slope vanishes."""
        return 1.0 / (self.amplitude * self.wavenumber ** 2)

    @property
    def phase_rate(self):
        """dφ/dt: +2πf for the puller, −2πf for the pusher."""
        sign = 1.0 if self.mode == "puller" else -1.0
        return sign * 2.0 * math.pi * self.frequency

    def phase(self, t):
        """φ(t) = ±2πf t (exact negation between the modes: see the module docstring)."""
        return self.phase_rate * t

    def displacement(self, xi, phase):
        """x2(ξ, φ) = A [sin(kξ + φ) − sin φ]."""
        phase = reduced_phase(phase)
        return self.amplitude * (np.sin(self.wavenumber * np.asarray(xi, dtype=float) + phase) - np.sin(phase))

    def slope(self, xi, phase):
        """∂x2/∂ξ = A k cos(kξ + φ)."""
        return self.amplitude * self.wavenumber * np.cos(self.wavenumber * np.asarray(xi, dtype=float)
                                                         + reduced_phase(phase))

    def curvature(self, xi, phase):
        """Signed curvature κ = x2'' / (1 + x2'²)^(3/2) of the centreline, x2'' = −A k² sin(kξ + φ)."""
        angle = self.wavenumber * np.asarray(xi, dtype=float) + reduced_phase(phase)
        slope = self.amplitude * self.wavenumber * np.cos(angle)
        return -self.amplitude * self.wavenumber**2 * np.sin(angle) / (1.0 + slope * slope) ** 1.5

    def shape(self, xi, phase):
        """Centreline points (…, 3) at parameters ξ (…) for the phase φ."""
        xi, x2 = np.broadcast_arrays(np.asarray(xi, dtype=float), self.displacement(xi, phase))
        return np.stack([xi, x2, np.zeros_like(xi)], axis=-1)

    def _elliptic_parameter(self):
        """(a, q): the largest slope a = Ak and the parameter q = a²/(1 + a²) of E."""
        a = self.amplitude * self.wavenumber
        return a, a * a / (1.0 + a * a)

    def arclength(self, xi, phase):
        """s(ξ, φ), the elliptic integral of the module docstring; ξ ≥ 0 and φ broadcast."""
        a, q = self._elliptic_parameter()
        phase = reduced_phase(phase)
        angle = self.wavenumber * np.asarray(xi, dtype=float) + phase
        return (math.sqrt(1.0 + a * a) / self.wavenumber * (ellipeinc(angle, q) - ellipeinc(phase, q)))[()]

    def _speed(self, xi, phase):
        """ds/dξ = √(1 + (A k cos(kξ + φ))²), in [1, √(1 + a²)]."""
        slope = self.slope(xi, phase)
        return np.sqrt(1.0 + slope * slope)

    def parameter_at(self, arclength, phase):
        """ξ with s(ξ, φ) = ``arclength`` (s ≥ 0 and φ broadcast), to a few rounding errors.

        Newton's method from ξ = s / ⟨ds/dξ⟩ (the mean speed over a wavelength,
        √(1 + a²) · 2E(q)/π), kept inside the bracket [s/√(1 + a²), s] (the speed lies in
        [1, √(1 + a²)]) by bisection whenever a step would leave it.
        """
        a, q = self._elliptic_parameter()
        target, phase = np.broadcast_arrays(np.asarray(arclength, dtype=float), reduced_phase(phase))
        low, high = target / math.sqrt(1.0 + a * a), target.copy()
        xi = np.clip(target / (math.sqrt(1.0 + a * a) * ellipe(q) * 2.0 / math.pi), low, high)
        tolerance = _PARAMETER_TOLERANCE * np.maximum(target, self.wavelength)
        for _ in range(_NEWTON_ITERATIONS):
            excess = self.arclength(xi, phase) - target
            high = np.where(excess > 0, xi, high)
            low = np.where(excess <= 0, xi, low)
            newton = xi - excess / self._speed(xi, phase)
            new = np.where((newton >= low) & (newton <= high), newton, 0.5 * (low + high))
            converged = (np.abs(new - xi) <= tolerance) | (high - low <= tolerance)
            xi = new
            if np.all(converged):
                return xi[()]
        raise RuntimeError(f"arclength inversion did not converge for s = {arclength}, φ = {phase} ({self})")
