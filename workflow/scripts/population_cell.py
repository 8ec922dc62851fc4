"""Simulate one tracked cell as itself: its population row and its trajectory (no rows
where the cell was not simulated; the row says why)."""

import pandas as pd

from leishsim.analysis.population import StandardApproach, population_row, population_table
from leishsim.dynamics.checkpoint import Checkpoint
from leishsim.io import read_table, write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer.measured import FREQUENCY_UNIT_HZ
from leishsim.swimmer.mesh_rule import MeshRule

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    params = snakemake.params
    approach = StandardApproach(**params.approach)
    rule = MeshRule.from_config(params.mesh, params.swimmer)
    beat = read_table(snakemake.input.beat)[0].to_dict("records")[0]
    parameters = {"approach": approach.as_dict(), "mesh": rule.as_dict(), "measured": beat}
    frequency = beat["frequency_hz"] / FREQUENCY_UNIT_HZ  # NaN where the video did not track
    checkpoint = Checkpoint(params.checkpoint, {**parameters, "code": params.code},
                            every=params.checkpoint_beats / frequency if frequency > 0 else 1.0)
    trajectory, row = population_row(snakemake.wildcards.source, beat, approach, rule, checkpoint=checkpoint)
    print(pd.Series(row).to_string())
    write_table(trajectory if trajectory is not None else pd.DataFrame(), snakemake.output.trajectory,
                parameters={**parameters, "status": row["status"]})
    write_table(population_table([row]), snakemake.output.row, parameters=parameters)
    checkpoint.remove()
