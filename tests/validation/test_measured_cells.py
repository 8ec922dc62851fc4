"""The chain video → tracking → mapping → simulation against its ground truth.

A synthetic video of a known cell is tracked, the tracked cell mapped to its virtual
promastigote (leishsim.swimmer.measured) and simulated from the standard approach; the
same cell simulated from its true parameters must have the same outcome and, for contact,
nearly the same time to contact. Two cells: the study's simulated cell (one wave on its
flagellum; its true parameters map to the paper's swimmer exactly, test_measured.py) and a
short-wave cell like the population's (three waves). Both are meshed alike (12 bands, the
coarse body) so that the comparison sees the tracking alone.
"""

import pytest

from leishsim.analysis.population import StandardApproach, population_row
from leishsim.swimmer.measured import PARAMETERS
from leishsim.swimmer.mesh_rule import MeshRule
from leishsim.video.analysis import analyse_video
from leishsim.video.io import write_avi
from leishsim.video.population import population_imaging
from leishsim.video.synth import CellParameters, frame_margin_um, render_video

IMAGING = population_imaging(0)  # 200 frames/s, 1.28 s, 0.25 µm/px
SAME_MESH = MeshRule(band_length_per_bend_radius=100.0, min_bands=12, body_subdivisions=1)
APPROACH = StandardApproach(theta_over_pi=0.35, start_gap=0.3, beats=20.0, steps_per_beat=10)
SWIMMING = {"swim_speed_um_s": 5.0, "turning_rate": 0.1, "initial_base_um": (30.0, 30.0)}
CELLS = {
    "study cell": CellParameters(28.0, 13.0, 1.8, 13.0, 11.0, **SWIMMING),
    "short wave": CellParameters(31.4, 5.0, 1.2, 15.0, 9.0, **SWIMMING),
}
#: the time to contact may differ by this fraction: the tracked parameters are within a few
#: per cent of the truth (results/tables/tracking_accuracy.csv); measured: 0.2 % for both cells
TIME_TOLERANCE = 0.05


@pytest.mark.parametrize("name", CELLS)
def test_a_tracked_cell_behaves_as_its_ground_truth(name, tmp_path):
    cell = CELLS[name]
    assert frame_margin_um(cell, IMAGING) > 0  # the cell stays in the frame
    frames, _ = render_video(cell, IMAGING, seed=5)
    write_avi(tmp_path / "cell.avi", frames, IMAGING.fps)
    tracked = analyse_video(tmp_path / "cell.avi", fps=IMAGING.fps, um_per_px=IMAGING.um_per_px).parameters()
    truth = {parameter: getattr(cell, parameter) for parameter in PARAMETERS}
    rows = {label: population_row("default", {"cell": name, "status": "analysed", **parameters}, APPROACH,
                                  SAME_MESH)[1]
            for label, parameters in (("truth", truth), ("tracked", tracked))}
    assert rows["truth"]["status"] == rows["tracked"]["status"] == "simulated"
    assert rows["truth"]["outcome"] == "contact"  # tip first, 3 µm from the wall
    assert rows["tracked"]["outcome"] == rows["truth"]["outcome"]
    assert rows["tracked"]["contact_part"] == rows["truth"]["contact_part"] == "flagellum"
    assert rows["tracked"]["time_to_contact_s"] == pytest.approx(rows["truth"]["time_to_contact_s"],
                                                                 rel=TIME_TOLERANCE)
    assert rows["tracked"]["contact_theta_over_pi"] == pytest.approx(rows["truth"]["contact_theta_over_pi"],
                                                                     abs=0.02)
