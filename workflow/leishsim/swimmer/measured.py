"""From a tracked cell's beat parameters to its own virtual promastigote.

A cell measured from video (:mod:`leishsim.video.analysis`: frequency f in Hz, wavelength
λ, amplitude A, flagellum length L_f and body length L_b in µm) becomes a
:class:`~leishsim.swimmer.promastigote.VirtualPromastigote` in the simulation's units,
lengths of 10 µm and times of 0.1 s (Walker et al. 2019, §2.4):

    Beat(A/10, λ/10, f/10, puller),   Morphology(L_b/10, W_b/10, L_f/10, W_f/10, …)

with the body width W_b = 3.5 µm and the flagellum width W_f = 0.3 µm of Wheeler et al.
(2011) unless measured. Each value's standard error is carried along in the same scaling
(:meth:`MeasuredCell.simulation_parameters`).

Which cells can be simulated, and on what mesh: :mod:`leishsim.swimmer.mesh_rule`.
"""

import math
from dataclasses import dataclass, field

from leishsim.swimmer.beat import Beat

#: the simulation's units: lengths of 10 µm, times of 0.1 s, so frequencies of 10 Hz
LENGTH_UNIT_UM = 10.0
TIME_UNIT_S = 0.1
FREQUENCY_UNIT_HZ = 10.0
#: widths of Wheeler et al. (2011), the study's Fig. 4a, where a video does not measure them
BODY_WIDTH_UM = 3.5
FLAGELLUM_WIDTH_UM = 0.3
#: the measured parameters (a beat table's columns) and each one's standard error column
PARAMETERS = ("frequency_hz", "wavelength_um", "amplitude_um", "flagellum_length_um", "body_length_um")


def standard_error_column(parameter):
    """"wavelength_um" -> "wavelength_se_um", "frequency_hz" -> "frequency_se_hz"."""
    name, unit = parameter.rsplit("_", 1)
    return f"{name}_se_{unit}"


class NotSimulated(ValueError):
    """A measured cell outside what the mesh and the solver are validated for; the message
    is the reason, written into the population table."""


@dataclass(frozen=True)
class MeasuredCell:
    """A cell's beat and shape as measured, in Hz and µm, with each value's standard error.

    ``standard_errors``: {parameter: standard error} for any of :data:`PARAMETERS` (same
    units; missing or NaN: unknown).
    """

    frequency_hz: float
    wavelength_um: float
    amplitude_um: float
    flagellum_length_um: float
    body_length_um: float
    body_width_um: float = BODY_WIDTH_UM
    flagellum_width_um: float = FLAGELLUM_WIDTH_UM
    standard_errors: dict = field(default_factory=dict, compare=False, hash=False)

    def __post_init__(self):
        bad = [f"{name} = {getattr(self, name)!r}" for name in (*PARAMETERS, "body_width_um", "flagellum_width_um")
               if not (math.isfinite(getattr(self, name)) and getattr(self, name) > 0)]
        if bad:
            raise NotSimulated(f"measured parameters must be finite and positive: {', '.join(bad)}")
        unknown = sorted(set(self.standard_errors) - set(PARAMETERS))
        if unknown:
            raise ValueError(f"standard errors of unknown parameters {unknown}; known: {list(PARAMETERS)}")

    @classmethod
    def from_row(cls, row):
        """From a beat table's row (a mapping with :data:`PARAMETERS` and, where present,
        their ``…_se_…`` columns)."""
        errors = {name: float(row[standard_error_column(name)]) for name in PARAMETERS
                  if standard_error_column(name) in row}
        return cls(**{name: float(row[name]) for name in PARAMETERS}, standard_errors=errors)

    @property
    def bend_radius_um(self):
        """ρ = 1/(A k²), the beat's tightest bend (at its crests), µm."""
        return self.beat().bend_radius * LENGTH_UNIT_UM

    def beat(self):
        """The measured beat in the simulation's units (a puller: the wave runs tip to base)."""
        return Beat(amplitude=self.amplitude_um / LENGTH_UNIT_UM, wavelength=self.wavelength_um / LENGTH_UNIT_UM,
                    frequency=self.frequency_hz / FREQUENCY_UNIT_HZ, mode="puller")

    def simulation_parameters(self):
        """{name: (value, standard error)} of the beat and shape in the simulation's units
        (amplitude, wavelength, frequency, flagellum_length, body_length; NaN: unknown)."""
        units = {"frequency_hz": ("frequency", FREQUENCY_UNIT_HZ), "wavelength_um": ("wavelength", LENGTH_UNIT_UM),
                 "amplitude_um": ("amplitude", LENGTH_UNIT_UM),
                 "flagellum_length_um": ("flagellum_length", LENGTH_UNIT_UM),
                 "body_length_um": ("body_length", LENGTH_UNIT_UM)}
        return {name: (getattr(self, parameter) / unit, self.standard_errors.get(parameter, math.nan) / unit)
                for parameter, (name, unit) in units.items()}
