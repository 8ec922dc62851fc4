"""Microscopy videos on disk: lossless FFV1 AVI (written and read) and TIFF stacks (read).

Frames are 8-bit greyscale arrays (frames, height, width), read frame-exactly: every
frame in order, none dropped or repeated, so frame k is at time k / fps.

A damaged file (a copy cut short, the usual fault) is refused, not analysed on the frames
that decode: an AVI whose header lists more frames than decode and whose RIFF chunks run
past the end of the file, a TIFF whose chain of pages points past it. Part of a beat would
give a cell other numbers without a word, and a cut copy is mended by copying it again. A
whole file with frames that do not decode is refused too (frame-exact timing needs every
frame), in words that do not call it cut.
"""

import os
import struct
from pathlib import Path

import cv2
import numpy as np

from leishsim.io import DamagedFile

VIDEO_SUFFIXES = (".avi", ".tif", ".tiff")


class VideoError(ValueError):
    """A video that cannot be used: unreadable, empty, too short or of the wrong kind."""


class DamagedVideo(VideoError, DamagedFile):
    """A video file that is cut short or corrupt: some of its frames cannot be read."""


def write_avi(path, frames, fps):
    """Write uint8 frames (n, h, w) as a lossless FFV1 AVI; the file appears when complete."""
    frames = np.asarray(frames)
    if frames.ndim != 3 or frames.dtype != np.uint8 or len(frames) == 0:
        raise ValueError(f"{path}: frames must be a non-empty uint8 array (n, h, w), got {frames.dtype} {frames.shape}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.stem + ".partial" + path.suffix)
    height, width = frames.shape[1:]
    writer = cv2.VideoWriter(str(partial), cv2.VideoWriter_fourcc(*"FFV1"), float(fps), (width, height), False)
    if not writer.isOpened():
        raise OSError(f"{path}: OpenCV cannot open an FFV1 writer")
    try:
        for frame in frames:
            writer.write(frame)
    finally:
        writer.release()
    os.replace(partial, path)


def read_video(path, *, min_frames=1):
    """All frames of an AVI or a TIFF stack as uint8 greyscale, shape (n, h, w).

    Raises VideoError naming the file if it is missing, unreadable, of another type,
    empty, or has fewer than ``min_frames`` frames, and DamagedVideo (a VideoError) if
    some of its frames cannot be read, with their numbers (1-based).
    """
    path = Path(path)
    if path.suffix.lower() not in VIDEO_SUFFIXES:
        raise VideoError(f"{path}: not a video this tool reads (use one of {', '.join(VIDEO_SUFFIXES)})")
    if not path.is_file():
        raise VideoError(f"{path}: no such video file")
    frames = _read_tiff(path) if path.suffix.lower() in (".tif", ".tiff") else _read_avi(path)
    if len(frames) == 0:
        raise VideoError(f"{path}: the video is empty or unreadable (no frame could be decoded)")
    if len(frames) < min_frames:
        raise VideoError(f"{path}: the video has {len(frames)} frames, fewer than the {min_frames} needed")
    frames = np.stack([_greyscale(frame) for frame in frames])
    if frames.dtype == np.uint16:
        # a 16-bit camera stack: rescale to 8 bits by the range of the whole video
        low, high = float(frames.min()), float(frames.max())
        frames = np.round((frames - low) * (255.0 / max(high - low, 1.0))).astype(np.uint8)
    if frames.dtype != np.uint8:
        raise VideoError(f"{path}: unsupported pixel type {frames.dtype} (8- or 16-bit greyscale expected)")
    return frames


def _read_avi(path):
    capture = cv2.VideoCapture(str(path))
    if not capture.isOpened():
        raise VideoError(f"{path}: OpenCV cannot open the video")
    # the AVI header's frame count (for a container without one, OpenCV's duration × fps)
    listed = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
    frames = []
    while True:
        ok, frame = capture.read()
        if not ok:
            break
        frames.append(frame)
    capture.release()
    if len(frames) < listed:
        cut = riff_cut(path)
        if cut:
            raise DamagedVideo(path, f"frames {len(frames) + 1}–{listed} of {listed} unreadable: the file is cut "
                                     f"({cut})")
        # a whole file: frames dropped by the camera's software or a codec read only in part,
        # and either breaks the frame-exact timing (frame k at k / fps)
        raise VideoError(f"{path}: {len(frames)} of the {listed} frames its header lists decode, though the file "
                         "is whole (dropped frames, or a codec OpenCV decodes only in part); frame-exact timing "
                         "needs every frame")
    return frames


def riff_cut(path):
    """Where a RIFF file (an AVI) is cut short, in words, or None if it is whole or not RIFF.

    The file is a chain of chunks ``RIFF``, size (4 bytes, little-endian), content of that
    many bytes, padded to even (AVI and its OpenDML extension past 1 GB, one ``RIFF`` ``AVIX``
    chunk after another); it is cut when a chunk's size runs past the end of the file.
    """
    with open(path, "rb") as file:
        size = os.fstat(file.fileno()).st_size
        position = 0
        while position + 8 <= size:
            file.seek(position)
            header = file.read(8)
            if header[:4] != b"RIFF":
                return None
            end = position + 8 + int.from_bytes(header[4:], "little")
            if end > size:
                return f"its RIFF chunk at byte {position} runs to byte {end}, the file ends at byte {size}"
            position = end + end % 2
    return None


def _read_tiff(path):
    pages = tiff_page_count(path)
    ok, frames = cv2.imreadmulti(str(path), flags=cv2.IMREAD_ANYDEPTH | cv2.IMREAD_GRAYSCALE)
    if not ok:
        raise VideoError(f"{path}: OpenCV cannot read the TIFF stack")
    if len(frames) < pages:
        # the chain of pages is whole (tiff_page_count), so these pages are stored in a way
        # OpenCV does not decode (compression, bit depth), not lost
        raise VideoError(f"{path}: pages {len(frames) + 1}–{pages} of {pages} do not decode (a compression or "
                         "pixel type OpenCV does not read)")
    return list(frames)


def tiff_page_count(path):
    """The number of pages (frames) of a TIFF or BigTIFF file, by walking its chain of image
    file directories (TIFF 6.0, section 2; BigTIFF: 8-byte offsets and counts, its header's
    bytes 4–7 the offset size 8 and 0).

    Raises VideoError if the file is not a TIFF, and DamagedVideo if the chain points past
    the end of the file (the file is cut, so its frame count is unknown) or back into itself.
    """
    with open(path, "rb") as file:
        size = os.fstat(file.fileno()).st_size
        header = file.read(8)
        order = {b"II": "<", b"MM": ">"}.get(header[:2])
        version = struct.unpack(order + "H", header[2:4])[0] if order and len(header) >= 4 else None
        if version == 43 and (len(header) < 8 or struct.unpack(order + "HH", header[4:8]) != (8, 0)):
            version = None
        if version not in (42, 43):
            raise VideoError(f"{path}: not a TIFF file (no TIFF header)")
        offset_format, count_format, entry_bytes = ("I", "H", 12) if version == 42 else ("Q", "Q", 20)

        def field(form, at, pages):
            if at + struct.calcsize(form) > size:
                raise DamagedVideo(path, f"frames after {pages} unreadable: the file is cut "
                                         f"(page {pages + 1}'s directory lies past its end, byte {size})")
            file.seek(at)
            return struct.unpack(order + form, file.read(struct.calcsize(form)))[0]

        pages, seen = 0, set()
        position = field(offset_format, 4 if version == 42 else 8, pages)
        while position != 0:
            if position in seen:
                raise DamagedVideo(path, f"its chain of pages loops back after page {pages}")
            seen.add(position)
            entries = field(count_format, position, pages)
            position = field(offset_format, position + struct.calcsize(count_format) + entries * entry_bytes, pages)
            pages += 1
    return pages


def _greyscale(frame):
    return cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY) if frame.ndim == 3 else frame
