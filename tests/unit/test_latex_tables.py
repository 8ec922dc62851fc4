"""The LaTeX tabulars of the workflow's tables: what each cell shows."""

import numpy as np
import pandas as pd

from leishsim.latex_tables import beat_parameters_tabular, long_time_tabular


def test_run_table_names_the_contact_only_for_contact_and_marks_no_force():
    rows = pd.DataFrame([
        {"run": "collision", "theta_over_pi": 0.35, "h": 1.4, "roll_over_pi": 0.0, "start_phase": 0.0,
         "wall_force": 0.0, "beats": 40, "outcome": "contact", "final_theta_over_pi": 0.341, "final_h": 0.62,
         "final_roll_over_pi": 0.0, "contact_part": "flagellum", "contact_distance_from_tip": 0.0051},
        {"run": "puller_parallel", "theta_over_pi": 0.5, "h": 0.25, "roll_over_pi": 0.1, "start_phase": 0.5,
         "wall_force": 1e4, "beats": 40, "outcome": "deflected", "final_theta_over_pi": 0.579, "final_h": 0.759,
         "final_roll_over_pi": 0.0123, "contact_part": "", "contact_distance_from_tip": np.nan}])
    lines = long_time_tabular(rows).splitlines()
    assert lines[4] == (r"collision & (0.35, 1.4, 0) & 0 & — & 40 & contact & (0.341, 0.620, 0.000) & "
                        r"flagellum, 0.005 from tip \\")
    assert lines[5] == (r"puller\_parallel & (0.5, 0.25, 0.1) & 0.5 & 1e4 & 40 & deflected & "
                        r"(0.579, 0.759, 0.012) &  \\")


def test_beat_parameter_table_shows_mean_and_sd_and_the_literature_widths():
    summary = pd.DataFrame([{"feature": "Dominant frequency", "column": "frequency_hz", "mean": 18.6184,
                             "sd": 2.345, "unit": "Hz", "cells": 3},
                            {"feature": "Body length", "column": "body_length_um", "mean": 7.0911,
                             "sd": 0.9, "unit": "µm", "cells": 3}])
    lines = beat_parameters_tabular(summary).splitlines()
    assert lines[4] == r"Dominant frequency & $18.6 \pm 2.35$ \si{\hertz}\\"
    assert lines[5] == r"Body length & $7.09 \pm 0.9$ \si{\um}\\"
    assert lines[6].startswith(r"Body width & 3.5 \si{\um}")
    assert lines[0] == r"\begin{tabular}{ll}" and lines[-1] == r"\end{tabular}"
