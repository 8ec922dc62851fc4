"""Result tables: deterministic bytes, provenance, atomic writes, mesh round trip."""

import numpy as np
import pandas as pd
import pytest

from leishsim.geometry import capped_tube, icosphere
from leishsim.io import DamagedFile, frame_to_meshes, meshes_to_frame, read_table, write_table


def test_table_round_trip_is_deterministic_and_carries_provenance(tmp_path):
    frame = pd.DataFrame({"h": [1.0, 0.5, 2.0], "theta": [0.1, 0.2, 0.3]})
    parameters = {"grid": [3, 4], "mode": "puller"}
    write_table(frame, tmp_path / "a.parquet", parameters=parameters, sort_by=["h"])
    write_table(frame.iloc[::-1], tmp_path / "b.parquet", parameters=parameters, sort_by=["h"])
    assert (tmp_path / "a.parquet").read_bytes() == (tmp_path / "b.parquet").read_bytes()
    back, provenance = read_table(tmp_path / "a.parquet")
    assert back["h"].tolist() == [0.5, 1.0, 2.0]
    assert provenance["parameters"] == parameters
    assert len(provenance["parameters_sha256"]) == 64
    assert not list(tmp_path.glob("*.partial"))


def test_failed_write_leaves_no_file(tmp_path):
    frame = pd.DataFrame({"bad": [object()]})
    with pytest.raises(ValueError, match="column bad"):  # pyarrow's ArrowInvalid names the column
        write_table(frame, tmp_path / "c.parquet", parameters={})
    assert not (tmp_path / "c.parquet").exists()


def test_reading_a_foreign_parquet_is_refused(tmp_path):
    pd.DataFrame({"x": [1]}).to_parquet(tmp_path / "foreign.parquet")
    with pytest.raises(ValueError, match="no provenance"):
        read_table(tmp_path / "foreign.parquet")


def test_a_table_cut_short_or_emptied_is_named_as_damaged(tmp_path):
    path = tmp_path / "table.parquet"
    write_table(pd.DataFrame({"x": np.arange(1000.0)}), path, parameters={})
    whole = path.read_bytes()
    for size in (len(whole) // 2, 0):
        path.write_bytes(whole[:size])
        with pytest.raises(DamagedFile, match="table.parquet: damaged: not a readable parquet table") as error:
            read_table(path)
        assert error.value.path == path
    with pytest.raises(FileNotFoundError):  # missing is not damaged
        read_table(tmp_path / "missing.parquet")


def test_mesh_round_trip():
    line = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    meshes = {"body": icosphere(1), "flagellum": capped_tube(line, 0.05, n_bands=4, points_per_band=6, cap_rings=1)}
    back = frame_to_meshes(meshes_to_frame(meshes))
    assert set(back) == set(meshes)
    for part, mesh in meshes.items():
        np.testing.assert_array_equal(back[part].vertices[back[part].faces], mesh.vertices[mesh.faces])
        assert back[part].is_watertight()
