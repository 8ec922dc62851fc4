"""The manuscript's generated values: names, number formatting, LaTeX escaping."""

import numpy as np
import pandas as pd
import pytest

from conftest import requires_tex
from leishsim.manuscript import format_value, table_values, value_name, values_tex


def test_value_names_are_lower_case_paths():
    assert value_name("drag", "angle", 0.6, 0.5, "drag_difference") == "drag/angle/0.6/0.5/drag_difference"
    assert value_name("tracking", "low_snr", "Flag. wavelength", "bias") == "tracking/low_snr/flag._wavelength/bias"
    assert value_name("sweeps", 10000.0) == "sweeps/10000"
    with pytest.raises(ValueError, match="empty part"):
        value_name("drag", "  ")


@pytest.mark.parametrize("value, text", [
    (12.7251, "12.7"), (0.0012345, "0.00123"), (3.0, "3"), (7, "7"), (0.5, "0.500"),
    (-0.097, r"\ensuremath{-0.0970}"), (2.5e-11, r"\ensuremath{2.50\times10^{-11}}"),
    (np.nan, "n/a"), (True, "yes"), ("tip_first & body", r"tip\_first \& body"), (0.0, "0"),
])
def test_numbers_and_text_are_formatted_for_latex(value, text):
    assert format_value(value) == text


def test_every_non_key_cell_is_a_value():
    frame = pd.DataFrame({"run": ["a", "b"], "h": [0.25, 1.5], "outcome": ["contact", "deflected"]})
    values = table_values("long_time", frame, ["run"])
    assert values == {"long_time/a/h": "0.250", "long_time/a/outcome": "contact",
                      "long_time/b/h": "1.50", "long_time/b/outcome": "deflected"}


def test_rows_with_the_same_name_are_refused():
    frame = pd.DataFrame({"h": [0.6, 0.6], "value": [1.0, 2.0]})
    with pytest.raises(ValueError, match="add a key column"):
        table_values("drag", frame, ["h"])


def test_values_file_defines_each_value_once():
    tex = values_tex({"b/x": "2", "a/y": "1"})
    assert tex.index(r"\lsv@def{a/y}{1}") < tex.index(r"\lsv@def{b/x}{2}")
    assert r"\PackageError" in tex and tex.rstrip().endswith(r"\makeatother")


def test_config_leaves_are_values_and_lists_are_left_out():
    from leishsim.manuscript import mapping_values

    values = mapping_values("config", {"swimmer": {"flagellum_bands": 25, "body_length": 1.1},
                                       "drag_difference": {"h": [0.6, 0.8]}})
    assert values == {"config/swimmer/flagellum_bands": "25", "config/swimmer/body_length": "1.10"}


def test_missing_tex_names_the_packages_to_install(monkeypatch, tmp_path):
    import leishsim.manuscript as manuscript

    monkeypatch.setattr(manuscript.shutil, "which", lambda tool: None if tool == "pdflatex" else "/usr/bin/x")
    with pytest.raises(RuntimeError, match="pdflatex not found.*apt-get install latexmk texlive-latex-base"):
        manuscript.build_pdf(tmp_path / "ms.tex", tmp_path, log=tmp_path / "log", bibliography_directory=tmp_path)
    assert not (tmp_path / "ms.pdf").exists()


@requires_tex
def test_values_typeset_and_an_unknown_name_stops_latex(tmp_path, monkeypatch):
    from leishsim.manuscript import build_pdf

    monkeypatch.chdir(tmp_path)
    (tmp_path / "values.tex").write_text(values_tex({"long_time/collision/outcome": "contact"}))
    body = r"\documentclass{article}\input{values.tex}\begin{document}%s\end{document}"
    (tmp_path / "good.tex").write_text(body % r"\val{long_time/collision/outcome}")
    assert build_pdf("good.tex", "out", log="good.log", bibliography_directory=".").is_file()
    (tmp_path / "bad.tex").write_text(body % r"\val{long_time/collision/outcom}")
    with pytest.raises(RuntimeError, match="no generated value named long_time/collision/outcom"):
        build_pdf("bad.tex", "out", log="bad.log", bibliography_directory=".")
