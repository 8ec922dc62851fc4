"""The single-sine beat: arclength conservation, the tip parameter, pusher = reversed puller,
in the simulation's units and in the videos' (µm, s), scalar and broadcast."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from leishsim.swimmer.beat import Beat

PHASES = np.linspace(-7.0, 7.0, 23)
# the study's mean cell in µm and Hz: a slope Ak of 2.6, three and a half waves
VIDEO_BEAT = Beat(amplitude=1.77, wavelength=4.21, frequency=31.4)


def reference_arclength(beat, xi, phase):
    """∫_0^ξ √(1 + (A k cos(kξ' + φ))²) dξ' by adaptive quadrature (independent of the
    closed form in Beat)."""
    def speed(x):
        return math.sqrt(1.0 + (beat.amplitude * beat.wavenumber * math.cos(beat.wavenumber * x + phase)) ** 2)
    return quad(speed, 0.0, xi, limit=400, epsabs=0.0, epsrel=2e-14)[0]


@pytest.mark.parametrize("beat, lengths", [(Beat(), (0.1, 0.7, 1.2)), (VIDEO_BEAT, (0.5, 6.0, 13.9))])
def test_arclength_matches_direct_quadrature(beat, lengths):
    for phase in PHASES[::4]:
        for xi in lengths:
            assert beat.arclength(xi, phase) == pytest.approx(reference_arclength(beat, xi, phase), rel=1e-13)


@pytest.mark.parametrize("beat, length", [(Beat(), 1.3), (VIDEO_BEAT, 14.9)])
def test_tip_parameter_conserves_flagellum_length(beat, length):
    for phase in PHASES:
        tip = beat.parameter_at(length, phase)
        assert abs(reference_arclength(beat, tip, phase) - length) <= 1e-12 * length
        assert length / math.sqrt(1 + (beat.amplitude * beat.wavenumber) ** 2) < tip < length


def test_every_method_broadcasts_as_its_scalar_calls():
    beat = VIDEO_BEAT
    phases = PHASES[:, None]
    lengths = np.linspace(0.0, 14.9, 7)
    xi = beat.parameter_at(lengths, phases)
    assert xi.shape == (len(PHASES), len(lengths))
    for i, j in [(0, 0), (3, 6), (22, 2)]:
        assert xi[i, j] == pytest.approx(beat.parameter_at(lengths[j], PHASES[i]), rel=1e-14, abs=1e-14)
        assert beat.arclength(xi, phases)[i, j] == pytest.approx(lengths[j], rel=1e-13, abs=1e-13)
    assert beat.shape(xi, phases).shape == (len(PHASES), len(lengths), 3)
    assert isinstance(beat.parameter_at(1.0, 0.3), float) and isinstance(beat.arclength(1.0, 0.3), float)


def test_slope_and_curvature_are_the_derivatives_of_the_displacement():
    beat = VIDEO_BEAT
    xi, step = np.linspace(0.0, 12.0, 41), 1e-4
    for phase in (-2.0, 0.4, 3.0):
        x2 = [beat.displacement(xi + d * step, phase) for d in (-1, 0, 1)]
        first, second = (x2[2] - x2[0]) / (2 * step), (x2[2] - 2 * x2[1] + x2[0]) / step**2
        np.testing.assert_allclose(beat.slope(xi, phase), first, rtol=0, atol=1e-7)
        np.testing.assert_allclose(beat.curvature(xi, phase), second / (1 + first**2) ** 1.5, rtol=0, atol=1e-5)


def test_pusher_shape_is_the_puller_shape_at_reversed_time():
    puller, pusher = Beat(mode="puller"), Beat(mode="pusher")
    xi = np.linspace(0.0, 1.2, 9)
    for t in (0.013, 0.2, -0.31):
        np.testing.assert_array_equal(pusher.shape(xi, pusher.phase(t)), puller.shape(xi, puller.phase(-t)))


@pytest.mark.parametrize("field, value", [("mode", "sideways"), ("frequency", 0.0), ("amplitude", -0.1),
                                          ("amplitude", 0.0)])
def test_invalid_beat_is_refused(field, value):
    with pytest.raises(ValueError, match=field):
        Beat(**{field: value})


def test_shape_and_tip_do_not_depend_on_how_many_beats_have_passed():
    """The shape is 2π-periodic in φ; after 100 beats the inversion still converges and the
    centreline agrees with the first beat's to the round-off of the phase."""
    beat = Beat(mode="pusher")
    phase = 0.7
    later = phase - 2 * np.pi * 100
    xi = np.linspace(0, beat.parameter_at(1.3, phase), 50)
    assert beat.parameter_at(1.3, later) == pytest.approx(beat.parameter_at(1.3, phase), abs=1e-12)
    assert np.allclose(beat.shape(xi, later), beat.shape(xi, phase), rtol=0, atol=1e-12)
