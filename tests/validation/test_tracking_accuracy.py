"""The tracker's beat parameters against the ground truth of videos from two renderers: the
workflow's own (``leishsim.video.synth``) and an independent one
(``tests/reference_microscope.py``: another PSF, halo, flagellum and body profile, noise
model and motion blur), for three cells from the study's typical beat to a long wave.

The tracker's target is a median bias below 2 % for every parameter; the benchmark
``tests/benchmarks/tracking_bias.py`` measures it on 40 cells per imaging condition. This test
holds every one of the three cells per renderer, not their median, to about twice the largest
error measured on them.
"""

import pytest
import reference_microscope

from leishsim.video.analysis import analyse_video
from leishsim.video.io import write_avi
from leishsim.video.synth import CellParameters, Imaging, beat_parameters, render_video

IMAGING = Imaging(fps=200.0, n_frames=128, size=(200, 200), um_per_px=0.25)
SWIMMING = {"swim_speed_um_s": 6.0, "turning_rate": 0.2}
CELLS = [
    CellParameters(31.4, 4.21, 1.77, 14.9, 9.81, initial_base_um=(26.0, 24.0), **SWIMMING),  # the mean measured cell
    CellParameters(28.0, 13.0, 1.8, 13.0, 11.0, initial_base_um=(28.0, 22.0), initial_phase=1.0, **SWIMMING),
    CellParameters(40.0, 5.5, 1.2, 17.0, 7.5, initial_base_um=(24.0, 26.0), initial_phase=2.5, **SWIMMING),
]
#: the largest |relative error| of the six videos, measured 2026-12-24: frequency 1.1e-3,
#: wavelength 1.6e-3, amplitude 1.02e-2, flagellum length 9.2e-3, body length 3.2e-3; the
#: amplitude and flagellum length held to the 2 % target, a little under 2.5 times
MAX_ERROR = {"frequency_hz": 3e-3, "wavelength_um": 4e-3, "amplitude_um": 0.02, "flagellum_length_um": 0.02,
             "body_length_um": 8e-3}


def _render(renderer, cell, seed):
    if renderer == "synth":
        return render_video(cell, IMAGING, seed)[0]
    return reference_microscope.render(cell, n_frames=IMAGING.n_frames, fps=IMAGING.fps,
                                       um_per_px=IMAGING.um_per_px, size=IMAGING.size, seed=seed)


@pytest.mark.parametrize("renderer", ["synth", "reference"])
def test_every_beat_parameter_of_every_cell_is_measured_within_two_per_cent(renderer, tmp_path, frame_margin_um):
    errors = []
    for seed, cell in enumerate(CELLS):
        assert frame_margin_um(cell, IMAGING) > 1.0
        path = tmp_path / f"cell_{seed}.avi"
        write_avi(path, _render(renderer, cell, seed), IMAGING.fps)
        measured = analyse_video(path, fps=IMAGING.fps, um_per_px=IMAGING.um_per_px).parameters()
        truth = beat_parameters(cell)
        errors.append({name: measured[name] / value - 1 for name, value in truth.items()})
    for name, tolerance in MAX_ERROR.items():
        worst = max(abs(error[name]) for error in errors)
        assert worst <= tolerance, (name, [round(error[name], 4) for error in errors])
