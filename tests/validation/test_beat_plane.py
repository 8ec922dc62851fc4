"""Beat-averaged beat-plane tilt rate: the kinematic formula, time reversal, the mirror
tilt → −tilt, the free-space limit and the mask."""

import numpy as np
import pytest

from leishsim.analysis.beat_plane import phase_tilt_rates, tilt_rate, tilt_rate_table
from leishsim.dynamics.rotations import rotation_from_vector
from leishsim.swimmer import Morphology, VirtualPromastigote
from leishsim.swimmer.frames import beat_plane_tilt, tilted_orientation

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)
PULLER = VirtualPromastigote(COARSE)
TILT = 0.1 * np.pi


@pytest.mark.parametrize("seed", range(4))
def test_tilt_rate_is_the_derivative_of_the_tilt(seed):
    """Against a central difference of beat_plane_tilt along the rotation exp(±Ω dt)."""
    rng = np.random.default_rng(seed)
    orientation = tilted_orientation(rng.uniform(0.1, 0.9) * np.pi, rng.choice([-1, 1]) * rng.uniform(0.05, 0.4))
    omega, dt = rng.normal(size=3), 1e-6
    ahead = beat_plane_tilt(rotation_from_vector(omega * dt) @ orientation)
    behind = beat_plane_tilt(rotation_from_vector(-omega * dt) @ orientation)
    assert tilt_rate(orientation, omega) == pytest.approx((ahead - behind) / (2 * dt), rel=1e-6)


def test_tilt_rate_is_undefined_without_tilt():
    assert np.isnan(tilt_rate(tilted_orientation(0.4 * np.pi, 0.0), np.ones(3)))


def test_pusher_rate_is_the_reversed_puller():
    puller = phase_tilt_rates(PULLER, 0.9, 0.45 * np.pi, TILT, n_phases=8)
    pusher = phase_tilt_rates(PULLER.with_mode("pusher"), 0.9, 0.45 * np.pi, TILT, n_phases=8)
    assert abs(puller.mean()) > 1e-4  # not trivially about zeros
    assert abs(pusher.mean() + puller.mean()) < 1e-9 * np.abs(puller).max()


def test_rate_is_even_in_the_tilt():
    """The mirror x̂3 → −x̂3 maps tilt onto −tilt and the cell (symmetric in its beat
    plane) onto itself at the same phase."""
    up = phase_tilt_rates(PULLER, 0.9, 0.45 * np.pi, TILT, n_phases=8)
    down = phase_tilt_rates(PULLER, 0.9, 0.45 * np.pi, -TILT, n_phases=8)
    assert np.max(np.abs(up - down)) < 1e-9 * np.abs(up).max()


def test_rate_vanishes_far_from_the_wall():
    near = phase_tilt_rates(PULLER, 0.9, 0.45 * np.pi, TILT, n_phases=8).mean()
    far = phase_tilt_rates(PULLER, 40.0, 0.45 * np.pi, TILT, n_phases=8).mean()
    assert abs(far) < 1e-3 * abs(near)


def test_table_masks_configurations_at_the_wall():
    table = tilt_rate_table(PULLER, [0.3 * np.pi], [0.2, 1.2], TILT, n_phases=4, contact_gap=1e-3)
    assert table["masked"].tolist() == [True, False]
    assert np.isnan(table["tilt_rate"].iloc[0]) and np.isfinite(table["tilt_rate"].iloc[1])
    assert table["tilt_rate_error"].iloc[1] >= 0
