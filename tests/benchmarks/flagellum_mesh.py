"""Benchmark: the flagellum mesh of this checkout against another checkout's, in turn.

Every time step of a run, and every phase of a frozen configuration, meshes the flagellum
at a new phase (the surface velocity takes two more). Here the study's swimmer meshes its
flagellum at the same distinct phases with both checkouts in one process (the other's
package copied under another name, as in ``tracker_ab.py``), one after the other, and
prints the seconds per mesh of each, their ratio, the largest vertex difference between
the two, and the LU yardstick (a dense LU of the solver's system for this swimmer, 3 × its
vertices + 6, timed in the same run).
Run: python tests/benchmarks/flagellum_mesh.py OTHER_CHECKOUT [phases, default 40]
"""

import sys
import tempfile
import time
from importlib import import_module
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).parent))
from tracker_ab import other_package  # noqa: E402
from yardstick import lu_seconds  # noqa: E402

CONFIG = Path(__file__).parents[2] / "config" / "config.yaml"


def main(checkout, phases=40):
    config = yaml.safe_load(CONFIG.read_text())
    this = import_module("leishsim.swimmer.promastigote").VirtualPromastigote
    with tempfile.TemporaryDirectory() as folder:
        (other_module,) = other_package(checkout, folder, modules=("swimmer.promastigote",))
        cells = {"this": this.from_config(config["swimmer"], config["beat"]),
                 "other": other_module.VirtualPromastigote.from_config(config["swimmer"], config["beat"])}
        for cell in cells.values():
            cell.morphology.flagellum_mesh(cell.centreline(0.5 / phases))  # compiles, loads caches
        seconds = {label: 0.0 for label in cells}
        largest_difference = 0.0
        for phase in np.arange(phases) / phases:
            vertices = {}
            for label, cell in cells.items():
                start = time.perf_counter()
                vertices[label] = cell.morphology.flagellum_mesh(cell.centreline(phase)).vertices
                seconds[label] += time.perf_counter() - start
            largest_difference = max(largest_difference, float(np.abs(vertices["this"] - vertices["other"]).max()))
        size = 3 * len(cells["this"].mesh(0.0).vertices) + 6
    lu = lu_seconds(size)
    for label, total in seconds.items():
        print(f"{label} checkout: {1e3 * total / phases:.2f} ms per flagellum mesh "
              f"({total / phases / lu:.3f} LU) over {phases} phases")
    print(f"other / this: {seconds['other'] / seconds['this']:.1f}; LU of {size} × {size}: {1e3 * lu:.2f} ms")
    print(f"largest vertex difference between the checkouts: {largest_difference:.2e} (10 µm)")


if __name__ == "__main__":
    main(sys.argv[1], *(int(argument) for argument in sys.argv[2:]))
