"""Movies are written in a codec browsers play: VP9 in WebM, read back frame for frame."""

import cv2
import numpy as np
import pytest

from conftest import codec_of
from leishsim.plots.movie import write_webm


def test_frames_are_written_as_vp9_webm(tmp_path):
    rng = np.random.default_rng(3)
    frames = [rng.integers(0, 255, (48, 64, 3), dtype=np.uint8) for _ in range(12)]
    path = tmp_path / "movie.webm"
    write_webm(frames, path, fps=10)
    assert codec_of(path) == ("webm", "V_VP9")
    capture = cv2.VideoCapture(str(path))
    read = 0
    while True:
        ok, frame = capture.read()
        if not ok:
            break
        assert frame.shape == (48, 64, 3)
        read += 1
    assert read == len(frames)
    assert not list(tmp_path.glob("*.partial*"))


def test_no_frames_is_an_error_and_leaves_no_file(tmp_path):
    with pytest.raises(ValueError, match="no frames"):
        write_webm([], tmp_path / "movie.webm", fps=10)
    assert not list(tmp_path.iterdir())
