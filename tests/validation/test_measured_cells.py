"""The chain video → tracking → mapping → simulation against its ground truth.

A synthetic video of a known cell is tracked, the tracked cell mapped to its virtual
promastigote (leishsim.swimmer.measured) and simulated from the standard approach; the
same cell simulated from its true parameters must have the same outcome and, for contact,
nearly the same time to contact. Two cells: the study's simulated cell (one wave on its
flagellum; its true parameters map to the paper's swimmer exactly, test_measured.py) and a
short-wave cell like the population's (three waves). Both are meshed alike (12 bands, the
coarse body) so that the comparison sees the tracking alone.

The time to contact is counted in the beat whose dip first brings the tip within the
contact gap (1e-3), so it jumps by a beat when a dip grazes that gap: the study cell's truth
touches in its fifth beat at a closest gap of 1.01e-3, while with its tracked parameters
(all within 1.4 %) the fifth dip stops at 1.25e-3, 25 nm short, and it touches one beat
later. So the times must agree to within one beat of the cell (and 5 %), and the
continuous measure of the approach, the closest gap of each beat, to within 0.15 µm (5 %
of the 3 µm start) over the whole approach.
"""

import numpy as np
import pytest

from leishsim.analysis.population import StandardApproach, population_row
from leishsim.swimmer.measured import PARAMETERS, TIME_UNIT_S
from leishsim.swimmer.mesh_rule import MeshRule
from leishsim.video.analysis import analyse_video
from leishsim.video.io import write_avi
from leishsim.video.population import population_imaging
from leishsim.video.synth import CellParameters, render_video

IMAGING = population_imaging(0)  # 200 frames/s, 1.28 s, 0.25 µm/px
SAME_MESH = MeshRule(band_length_per_bend_radius=100.0, min_bands=12, body_subdivisions=1,
                     swimming_speed_tolerance=None)
APPROACH = StandardApproach(theta_over_pi=0.35, start_gap=0.3, beats=20.0, steps_per_beat=10)
SWIMMING = {"swim_speed_um_s": 5.0, "turning_rate": 0.1, "initial_base_um": (30.0, 30.0)}
CELLS = {
    "study cell": CellParameters(28.0, 13.0, 1.8, 13.0, 11.0, **SWIMMING),
    "short wave": CellParameters(31.4, 5.0, 1.2, 15.0, 9.0, **SWIMMING),
}
#: beyond one beat, the time to contact may differ by this fraction: the tracked parameters
#: are within 1.5 % of the truth (results/tables/tracking_accuracy.csv)
TIME_TOLERANCE = 0.05
#: the closest gap of each beat may differ by this much (simulation units: 0.15 µm)
GAP_TOLERANCE = 0.015


@pytest.mark.parametrize("name", CELLS)
def test_a_tracked_cell_behaves_as_its_ground_truth(name, tmp_path, frame_margin_um):
    cell = CELLS[name]
    assert frame_margin_um(cell, IMAGING) > 0  # the cell stays in the frame
    frames, _ = render_video(cell, IMAGING, seed=5)
    write_avi(tmp_path / "cell.avi", frames, IMAGING.fps)
    tracked = analyse_video(tmp_path / "cell.avi", fps=IMAGING.fps, um_per_px=IMAGING.um_per_px).parameters()
    truth = {parameter: getattr(cell, parameter) for parameter in PARAMETERS}
    runs = {label: population_row("default", {"cell": name, "status": "analysed", **parameters}, APPROACH,
                                  SAME_MESH)
            for label, parameters in (("truth", truth), ("tracked", tracked))}
    rows = {label: row for label, (_, row) in runs.items()}
    assert rows["truth"]["status"] == rows["tracked"]["status"] == "simulated"
    assert rows["truth"]["outcome"] == "contact"  # tip first, 3 µm from the wall
    assert rows["tracked"]["outcome"] == rows["truth"]["outcome"]
    assert rows["tracked"]["contact_part"] == rows["truth"]["contact_part"] == "flagellum"
    period = 1.0 / cell.frequency_hz
    assert abs(rows["tracked"]["time_to_contact_s"] - rows["truth"]["time_to_contact_s"]) < (
        period + TIME_TOLERANCE * rows["truth"]["time_to_contact_s"])
    closest = {label: _closest_gap_per_beat(trajectory, cell.frequency_hz) for label, (trajectory, _) in runs.items()}
    beats = min(len(closest["truth"]), len(closest["tracked"]))
    np.testing.assert_allclose(closest["tracked"][:beats], closest["truth"][:beats], rtol=0, atol=GAP_TOLERANCE)
    assert rows["tracked"]["contact_theta_over_pi"] == pytest.approx(rows["truth"]["contact_theta_over_pi"],
                                                                     abs=0.02)


def _closest_gap_per_beat(trajectory, frequency_hz):
    """The least gap (simulation units) in each beat of a run, (beats,), from the first."""
    beat = np.floor(trajectory["t"].to_numpy() * TIME_UNIT_S * frequency_hz).astype(int)
    gap = trajectory["min_gap"].to_numpy()
    return np.array([gap[beat == n].min() for n in range(beat.max() + 1)])
