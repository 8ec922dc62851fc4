"""The single-sine beat: arclength conservation, the tip parameter, pusher = reversed puller."""

import numpy as np
import pytest
from scipy.special import ellipeinc

from leishsim.swimmer import Beat

PHASES = np.linspace(-7.0, 7.0, 23)


def test_arclength_matches_the_elliptic_integral():
    """s(ξ, φ) = √(1 + a²)/k [E(kξ + φ | m) − E(φ | m)], a = Ak, m = a²/(1 + a²): the
    incomplete elliptic integral of the second kind."""
    beat = Beat()
    k = beat.wavenumber
    a = beat.amplitude * k
    m = a * a / (1 + a * a)
    for phase in PHASES[::4]:
        for xi in (0.1, 0.7, 1.2):
            exact = np.sqrt(1 + a * a) / k * (ellipeinc(k * xi + phase, m) - ellipeinc(phase, m))
            assert beat.arclength(xi, phase) == pytest.approx(exact, rel=1e-14)


def test_tip_parameter_conserves_flagellum_length():
    beat = Beat()
    for phase in PHASES:
        tip = beat.parameter_at(1.3, phase)
        assert abs(beat.arclength(tip, phase) - 1.3) <= 1e-12
        assert 1.0 < tip < 1.3  # the wave shortens the projection on x1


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
    """The shape is 2π-periodic in φ; after 100 beats Newton still converges and the
    centreline agrees with the first beat's to the round-off of the phase."""
    beat = Beat(mode="pusher")
    phase = 0.7
    later = phase - 2 * np.pi * 100
    xi = np.linspace(0, beat.parameter_at(1.3, phase), 50)
    assert beat.parameter_at(1.3, later) == pytest.approx(beat.parameter_at(1.3, phase), abs=1e-12)
    assert np.allclose(beat.shape(xi, later), beat.shape(xi, phase), rtol=0, atol=1e-12)
