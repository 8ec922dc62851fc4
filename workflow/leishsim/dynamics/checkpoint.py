"""Checkpoints of a long trajectory, so that a killed job resumes where it was.

The state of :func:`~leishsim.dynamics.integrate.simulate` after an accepted step is all in
the last row of its trajectory table (time, x0, the rotation Q, the gap), so a checkpoint is
the table so far, written atomically with :func:`leishsim.io.write_table`. Its provenance
holds the parameters of the run it belongs to (the run spec and the hashes of the code that
computes it): a checkpoint of other parameters is discarded, never resumed. A resumed
trajectory is the uninterrupted one, row for row, because the stepping reads nothing but
that state.
"""

import logging
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from leishsim.io import provenance, read_table, write_table

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Checkpoint:
    """A trajectory's partial table at ``path``, saved every ``every`` time units of the run.

    ``parameters``: JSON-serialisable identity of the run (the same parameters give the same
    trajectory); ``every`` in units of 0.1 s (the beat period is 1/f = 0.357).
    """

    path: Path
    parameters: dict = field(hash=False)
    every: float

    def __post_init__(self):
        if not self.every > 0:
            raise ValueError(f"Checkpoint.every must be positive, got {self.every!r}")
        object.__setattr__(self, "path", Path(self.path))

    def load(self):
        """The saved rows (DataFrame) if a checkpoint of these parameters exists, else None;
        a checkpoint of other parameters, or one that cannot be read, is deleted."""
        if not self.path.is_file():
            return None
        try:
            table, saved = read_table(self.path)
        except (OSError, ValueError) as error:
            log.warning("checkpoint %s cannot be read (%s): discarded", self.path, error)
            self.remove()
            return None
        if saved["parameters_sha256"] != provenance(self.parameters)["parameters_sha256"]:
            log.warning("checkpoint %s belongs to other parameters or code: discarded, starting afresh", self.path)
            self.remove()
            return None
        return table

    def save(self, rows):
        """Write the trajectory rows so far (a list of row dicts)."""
        write_table(pd.DataFrame(rows), self.path, parameters=self.parameters)

    def remove(self):
        self.path.unlink(missing_ok=True)
