"""Result files: deterministic parquet with provenance, written atomically.

Every table the workflow writes goes through :func:`write_table`: rows in a fixed
order, no index, fixed writer options, and the provenance (package version and the
parameters that produced the table, with their hash) in the parquet schema
metadata under the key ``leishsim``. Files are written to a temporary name and
renamed, so a failed or interrupted job never leaves a file that looks complete.
"""

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from leishsim import __version__
from leishsim.geometry import TriangleMesh

PROVENANCE_KEY = b"leishsim"


class DamagedFile(ValueError):
    """A file that exists but cannot be read back whole (cut short, overwritten, not what its
    name says). ``path`` is the file; the message is "<path>: damaged: <problem>". The job
    runner (:mod:`leishsim.runtime`) tells how to rebuild a damaged workflow output."""

    def __init__(self, path, problem):
        super().__init__(f"{path}: damaged: {problem}")
        self.path = Path(path)


def run_table_path(name, root="results"):
    """The trajectory file of the long-time run ``name``: ``<root>/trajectories/<name>.parquet``,
    or for a sweep value, named ``<sweep>/<member>``, ``<root>/sweeps/<sweep>/<member>.parquet``.

    The run summary (``results/tables/long_time.csv``) names its rows the same way; with
    wildcards for names ("{run}", "{sweep}/{member}") it gives the rules' output patterns.
    """
    return f"{root}/{'sweeps' if '/' in name else 'trajectories'}/{name}.parquet"


def provenance(parameters):
    """Provenance record: package version, the parameters and their SHA-256 (of sorted JSON)."""
    canonical = json.dumps(parameters, sort_keys=True, separators=(",", ":"), default=str)
    return {
        "leishsim_version": __version__,
        "parameters": json.loads(canonical),
        "parameters_sha256": hashlib.sha256(canonical.encode()).hexdigest(),
    }


def write_table(frame, path, *, parameters, sort_by=None):
    """Write ``frame`` to parquet at ``path`` deterministically, with provenance.

    ``sort_by`` names the columns that fix the row order (a stable sort); the index
    is dropped. The file appears at ``path`` only once it is complete.
    """
    if sort_by is not None:
        frame = frame.sort_values(list(sort_by), kind="stable")
    table = pa.Table.from_pandas(frame.reset_index(drop=True), preserve_index=False)
    metadata = dict(table.schema.metadata or {})
    metadata[PROVENANCE_KEY] = json.dumps(provenance(parameters), sort_keys=True).encode()
    table = table.replace_schema_metadata(metadata)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    pq.write_table(table, partial, compression="zstd", write_statistics=False)
    os.replace(partial, path)


def read_table(path):
    """Read a parquet table written by :func:`write_table`: (DataFrame, provenance dict).

    Raises DamagedFile for a file that is not a whole parquet table (a cut file has no footer).
    """
    try:
        table = pq.read_table(path)
    except (FileNotFoundError, PermissionError, IsADirectoryError):
        raise  # the file is not there to read, not damaged
    except (pa.ArrowInvalid, OSError) as error:  # no footer; a corrupt page reads as an OSError
        # pyarrow's message repeats the path
        problem = str(error).replace(f" '{path}'", "")
        raise DamagedFile(path, f"not a readable parquet table ({problem})") from None
    metadata = table.schema.metadata or {}
    if PROVENANCE_KEY not in metadata:
        raise ValueError(f"{path}: not a leishsim table (no provenance metadata)")
    return table.to_pandas(), json.loads(metadata[PROVENANCE_KEY])


_CORNERS = [f"{corner}{axis}" for corner in "abc" for axis in ("x1", "x2", "x3")]


def meshes_to_frame(meshes):
    """Triangle soup of named meshes: one row per face, columns ``part``, ``face``, corners.

    ``meshes`` maps a part name to a :class:`TriangleMesh`; the corner columns are
    ``ax1 … cx3`` (corners a, b, c of each face, in its outward orientation).
    """
    frames = []
    for part, mesh in meshes.items():
        corners = mesh.vertices[mesh.faces].reshape(len(mesh.faces), 9)
        frame = pd.DataFrame(corners, columns=_CORNERS)
        frame.insert(0, "face", np.arange(len(mesh.faces)))
        frame.insert(0, "part", part)
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def frame_to_meshes(frame):
    """Inverse of :func:`meshes_to_frame`: dict part -> :class:`TriangleMesh`."""
    meshes = {}
    for part, rows in frame.groupby("part", sort=False):
        corners = rows.sort_values("face")[_CORNERS].to_numpy().reshape(-1, 3)
        vertices, faces = np.unique(corners, axis=0, return_inverse=True)
        meshes[part] = TriangleMesh(vertices, faces.reshape(-1, 3).astype(np.int64))
    return meshes
