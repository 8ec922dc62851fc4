"""Beat-averaged ḣ, θ̇ and roll rate ψ̇ on a (θ, h) grid, for the body and start roll of each listed run."""

import numpy as np
import pandas as pd

from leishsim.analysis.beat_plane import roll_rate_table
from leishsim.analysis.run_spec import RunSpec
from leishsim.analysis.runs import run_swimmer
from leishsim.io import write_table
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    tables = []
    for name, entry in params.runs.items():
        run = RunSpec.from_config(entry)
        cell = run_swimmer(params.swimmer, params.beat, run)
        table = roll_rate_table(cell, np.pi * np.asarray(params.grid["theta_over_pi"]), params.grid["h"], run.roll,
                                n_phases=params.n_phases, contact_gap=params.contact_gap)
        tables.append(table.assign(run=name, body_length=cell.morphology.body_length))
    rates = pd.concat(tables, ignore_index=True)
    print(rates.to_string())
    write_table(rates, snakemake.output[0], parameters={"swimmer": params.swimmer, "beat": params.beat,
                                                        "runs": params.runs, "grid": params.grid,
                                                        "n_phases": params.n_phases,
                                                        "contact_gap": params.contact_gap})
