"""Beat-averaged rates of a rolled configuration: θ and ψ read back, their rates against
finite differences, time reversal, the mirror ψ → −ψ, the free-space limit, the planar
limit (the phase plane's G) and the mask."""

import numpy as np
import pytest

from leishsim.analysis.beat_plane import RATES, configuration_rates, roll_rate_table
from leishsim.analysis.phase_plane import phase_samples, planar_rates
from leishsim.dynamics.rotations import rotation_from_vector
from leishsim.swimmer.frames import axis_angle, orientation_rates, planar_configuration, roll_angle, rolled_orientation
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

COARSE = Morphology(body_subdivisions=1, flagellum_bands=11)
PULLER = VirtualPromastigote(COARSE)
ROLL = 0.1 * np.pi


def rolled_samples(swimmer, h, theta, roll, n_phases=8):
    orientation = rolled_orientation(theta, roll)
    return phase_samples(swimmer, np.array([h, 0.0, 0.0]), orientation, configuration_rates, n_phases=n_phases)


@pytest.mark.parametrize("seed", range(4))
def test_angles_of_a_rolled_frame_are_read_back(seed):
    rng = np.random.default_rng(seed)
    theta, roll = rng.uniform(0.05, 0.95) * np.pi, rng.uniform(-0.95, 0.95) * np.pi
    orientation = rolled_orientation(theta, roll)
    assert axis_angle(orientation) == pytest.approx(theta, rel=1e-13)
    assert roll_angle(orientation) == pytest.approx(roll, rel=1e-13)
    # a turn of the whole frame about the wall normal changes neither
    yawed = rotation_from_vector(np.array([rng.normal(), 0.0, 0.0])) @ orientation
    assert (axis_angle(yawed), roll_angle(yawed)) == pytest.approx((theta, roll), rel=1e-12)


@pytest.mark.parametrize("seed", range(4))
def test_rates_are_the_derivatives_of_the_angles(seed):
    """Against central differences of axis_angle and roll_angle along exp(±Ω dt)."""
    rng = np.random.default_rng(seed)
    orientation = rolled_orientation(rng.uniform(0.1, 0.9) * np.pi, rng.uniform(-0.9, 0.9) * np.pi)
    omega, dt = rng.normal(size=3), 1e-6
    ahead, behind = (rotation_from_vector(sign * omega * dt) @ orientation for sign in (1, -1))
    theta_rate, roll_rate = orientation_rates(orientation, omega)
    assert theta_rate == pytest.approx((axis_angle(ahead) - axis_angle(behind)) / (2 * dt), rel=1e-6)
    assert roll_rate == pytest.approx((roll_angle(ahead) - roll_angle(behind)) / (2 * dt), rel=1e-6)


def test_a_roll_about_the_cell_axis_moves_psi_alone_and_an_in_plane_turn_theta_alone():
    """Ω along the cell axis x1 at θ = π/2 rolls the beat plane at the same rate; Ω along the
    beat-plane normal x3 at zero roll turns θ (the planar θ̇ = −Ω₃) and leaves ψ."""
    parallel = rolled_orientation(np.pi / 2, ROLL)
    assert orientation_rates(parallel, 0.7 * parallel[:, 0]) == pytest.approx((0.0, 0.7), abs=1e-14)
    planar = rolled_orientation(0.3 * np.pi, 0.0)
    assert orientation_rates(planar, np.array([0.0, 0.0, 0.4])) == pytest.approx((-0.4, 0.0), abs=1e-14)


def test_rates_are_undefined_with_the_axis_along_the_normal():
    assert np.all(np.isnan(orientation_rates(rolled_orientation(0.0, 0.2), np.ones(3))))


def test_zero_roll_gives_the_phase_plane_and_no_roll_rate():
    hdot, thetadot, rolldot = rolled_samples(PULLER, 0.9, 0.45 * np.pi, 0.0).mean(axis=0)
    planar = phase_samples(PULLER, *planar_configuration(0.9, 0.45 * np.pi), planar_rates, n_phases=8)
    assert (hdot, thetadot) == pytest.approx(tuple(planar.mean(axis=0)), rel=1e-12, abs=1e-15)
    assert abs(rolldot) < 1e-10 * abs(thetadot)


def test_pusher_rates_are_the_reversed_puller():
    puller = rolled_samples(PULLER, 0.9, 0.45 * np.pi, ROLL).mean(axis=0)
    pusher = rolled_samples(PULLER.with_mode("pusher"), 0.9, 0.45 * np.pi, ROLL).mean(axis=0)
    assert abs(puller[2]) > 1e-4  # not trivially about zeros
    assert np.max(np.abs(pusher + puller)) < 1e-9 * np.abs(puller).max()


def test_roll_rate_is_odd_and_the_others_even_in_the_roll():
    """The mirror x̂3 → −x̂3 maps ψ onto −ψ and the cell (symmetric in its beat plane) onto
    itself at the same phase."""
    up = rolled_samples(PULLER, 0.9, 0.45 * np.pi, ROLL)
    down = rolled_samples(PULLER, 0.9, 0.45 * np.pi, -ROLL)
    assert np.max(np.abs(up * [1, 1, -1] - down)) < 1e-9 * np.abs(up).max()


def test_roll_rate_vanishes_far_from_the_wall():
    near = rolled_samples(PULLER, 0.9, 0.45 * np.pi, ROLL)[:, 2].mean()
    far = rolled_samples(PULLER, 40.0, 0.45 * np.pi, ROLL)[:, 2].mean()
    assert abs(far) < 5e-5 * abs(near)  # 2.1e-5 at h = 40 (2026-12-24)


def test_the_map_is_the_rate_of_the_roll_angle_along_the_frozen_beat():
    """The roll-rate map's ψ̇ (the chain rule of :func:`orientation_rates`, averaged over the
    phases) against a finite difference of ψ itself: the frozen configuration's frame carried
    through one beat by the finite rotations exp(s Ω_k T/n), ψ read back by :func:`roll_angle`.

    With s = 0.01 the rotations are in the linear regime and the two agree to 1.7e-3 relative
    (2026-12-24). At s = 1, the beat's own rotations, the frame rolls 16 % faster than the map says
    (ψ̇ 9.4e-4 against 8.1e-4): the beat's wobble of the frame is of second order, and the map
    leaves it out by construction."""
    h, theta, n = 0.9, 0.45 * np.pi, 16
    start = rolled_orientation(theta, ROLL)
    omegas = phase_samples(PULLER, np.array([h, 0.0, 0.0]), start, lambda _, u, omega: omega, n_phases=n)
    mapped = rolled_samples(PULLER, h, theta, ROLL, n_phases=n)[:, 2].mean()
    scale, frame = 0.01, start
    for omega in omegas:
        frame = rotation_from_vector(scale * omega * PULLER.period / n) @ frame
    rolled = (roll_angle(frame) - ROLL) / (scale * PULLER.period)
    assert rolled == pytest.approx(mapped, rel=5e-3)


def test_table_masks_configurations_at_the_wall():
    table = roll_rate_table(PULLER, [0.3 * np.pi], [0.2, 1.2], ROLL, n_phases=4, contact_gap=1e-3)
    assert table["masked"].tolist() == [True, False]
    samples = rolled_samples(PULLER, 1.2, 0.3 * np.pi, ROLL, n_phases=4)
    for k, rate in enumerate(RATES):
        assert np.isnan(table[rate].iloc[0]) and np.isnan(table[f"{rate}_error"].iloc[0])
        assert table[rate].iloc[1] == pytest.approx(samples[:, k].mean(), rel=1e-12)
        assert table[f"{rate}_error"].iloc[1] == pytest.approx(abs(samples[:, k].mean() - samples[::2, k].mean()),
                                                               rel=1e-9)
    assert table["roll"].iloc[0] == ROLL and table["theta_over_pi"].iloc[0] == pytest.approx(0.3)
