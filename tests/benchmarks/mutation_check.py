"""Mutation check: does the test suite catch deliberate errors in the package?

For each mutation (an error about ten times a real regression) the tracked files of this
checkout, as they are in the working tree, are copied into a temporary directory, one
textual edit is made to one package source file of the copy (the original text must occur
exactly once, so the script fails loudly when the code moves), and
``python -m pytest -x -q -p no:cacheprovider <selection>`` runs in the copy with the copy's
``workflow`` first on PYTHONPATH and its own Numba cache. Prints, per mutation, the file
edited, the tests run, the first failing test (or NOT CAUGHT) and the seconds taken; exits
non-zero if a mutation was not caught.

Run: python3 tests/benchmarks/mutation_check.py [--only NAME] [--tests FILE ...] [--baseline]
(``--baseline`` first runs the unmutated copy on the same tests, which must pass.)
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

#: the tests each mutation is checked against (the issue's four errors, and the force's default
#: range, which the config never overrides)
TESTS = {
    # the kernels against their NumPy reference and the Blakelet's own identities, then the wall's solves
    "blakelet_image": ["tests/unit/test_kernels.py", "tests/validation/test_blakelet_wall_effects.py",
                       "tests/validation/test_resistance.py", "tests/validation/test_mobility.py"],
    # the force on a sphere against its closed form, then the solves and runs that use the force
    "wall_force_range": ["tests/validation/test_wall_force.py", "tests/unit/test_solve.py",
                         "tests/validation/test_swimming.py", "tests/validation/test_checkpoint.py"],
    # the same, for a doubled default range (the closed form of test_wall_force reads force.range)
    "wall_force_default_range": ["tests/validation/test_wall_force.py", "tests/unit/test_solve.py",
                                 "tests/validation/test_swimming.py", "tests/validation/test_checkpoint.py"],
    # Heun's order in the step, then the production step against half of it
    "heun_corrector": ["tests/validation/test_swimming.py", "tests/validation/test_time_step.py"],
    # the sine fit itself, the tracker on synthetic videos, then its accuracy against ground truth
    "sine_fit_amplitude": ["tests/unit/test_video_analysis.py", "tests/validation/test_tracking_accuracy.py"],
}

_IMAGE = """\
    return (normal * R0 * R0 - inv - lever, along * R0 * R1 + cross * R1, along * R0 * R2 + cross * R2,
            normal * R1 * R0 + cross * R1, along * R1 * R1 + diagonal, g12,
            normal * R2 * R0 + cross * R2, g12, along * R2 * R2 + diagonal)"""

#: name: (file, original text, replacement)
MUTATIONS = {
    # 1 % on every component of the wall image, which every solver path calls
    "blakelet_image": ("workflow/leishsim/stokes/kernels.py", _IMAGE,
                       _IMAGE.replace("return (", "g = (", 1) + "\n    return ("
                       + ", ".join(f"1.01 * g[{i}]" for i in range(9)) + ")"),
    # the force's decay length doubled where the force is evaluated
    "wall_force_range": ("workflow/leishsim/dynamics/wall_force.py",
                         "np.expm1(np.asarray(distance, dtype=float) / self.range)",
                         "np.expm1(np.asarray(distance, dtype=float) / (2.0 * self.range))"),
    # the default range, which every caller uses, doubled
    "wall_force_default_range": ("workflow/leishsim/dynamics/wall_force.py",
                                 "    range: float = 0.02\n", "    range: float = 0.04\n"),
    # the step takes the predictor (explicit Euler) instead of the trapezoidal corrector
    "heun_corrector": ("workflow/leishsim/dynamics/integrate.py",
                       "        x_new = x + 0.5 * dt * (U + predicted.velocity)\n"
                       "        Q_new = nearest_rotation(rotation_from_vector(0.5 * dt * (W + predicted.angular_velocity)) @ Q)\n",
                       "        x_new = x + dt * U\n"
                       "        Q_new = nearest_rotation(rotation_from_vector(dt * W) @ Q)\n"),
    # the fitted amplitude 2 % too large
    "sine_fit_amplitude": ("workflow/leishsim/video/analysis.py",
                           "    return np.hypot(a, b), k, np.arctan2(b, a)",
                           "    return 1.02 * np.hypot(a, b), k, np.arctan2(b, a)"),
}

TIMEOUT_S = 3600


def copy_tree(destination):
    """Copy the tracked files of REPO, as they are in its working tree, into ``destination``."""
    listed = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z"], capture_output=True, check=True).stdout
    for name in listed.decode().split("\0"):
        source = REPO / name
        if name and source.is_file():  # a file deleted in the working tree is left out
            (destination / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, destination / name)


def mutate(root, path, old, new):
    target = root / path
    text = target.read_text()
    count = text.count(old)
    if count != 1:
        sys.exit(f"{path}: the text to mutate occurs {count} times, not once; has the code moved?\n{old}")
    target.write_text(text.replace(old, new))


def environment(root):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(root / ".cache" / "numba"))
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(root / "workflow"), os.environ.get("PYTHONPATH")]))
    return env


def run_tests(root, tests):
    """(first failing test or None, its line of pytest's summary, seconds) of the tests in the copy at ``root``."""
    env = environment(root)
    found = subprocess.run([sys.executable, "-c", "import leishsim; print(leishsim.__file__)"], cwd=root, env=env,
                           capture_output=True, text=True, check=True).stdout.strip()
    if not Path(found).resolve().is_relative_to(root.resolve()):
        sys.exit(f"the copy imports leishsim from {found}, not from {root}")
    start = time.perf_counter()
    try:
        run = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *tests],
                             cwd=root, env=env, capture_output=True, text=True, timeout=TIMEOUT_S)
        output, code = run.stdout + run.stderr, run.returncode
    except subprocess.TimeoutExpired:
        return f"TIMEOUT after {TIMEOUT_S} s", "", time.perf_counter() - start
    seconds = time.perf_counter() - start
    failed = re.search(r"^(FAILED|ERROR) (\S+).*", output, re.MULTILINE)
    if failed:  # an ERROR (collection, fixture) may be a broken mutation rather than a caught one
        return failed.group(2) if failed.group(1) == "FAILED" else "ERROR " + failed.group(2), failed.group(0), seconds
    if code not in (0, 5):  # 5: no tests collected
        return f"pytest exit {code}", output[-3000:], seconds
    return None, output.strip().splitlines()[-1], seconds


def check(name, tests):
    """Row of the table for mutation ``name`` (None: the unmutated baseline)."""
    with tempfile.TemporaryDirectory(prefix="mutation-") as folder:
        root = Path(folder)
        copy_tree(root)
        path = "-"
        if name is not None:
            path, old, new = MUTATIONS[name]
            mutate(root, path, old, new)
        failed, line, seconds = run_tests(root, tests)
    verdict = failed or ("NOT CAUGHT" if name else "passed")
    # only a test that fails catches a mutation; an error, a timeout or a crash is a broken run
    caught = failed is not None and not failed.startswith(("ERROR", "TIMEOUT", "pytest exit"))
    print(f"{name or 'baseline'} ({seconds:.0f} s): {line[:300]}", flush=True)
    listed = " ".join(Path(t).name for t in tests) if name else f"all {len(tests)} of the selections"
    return name or "baseline", path, listed, verdict, seconds, failed, caught


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", choices=list(MUTATIONS), help="run this mutation only")
    parser.add_argument("--tests", nargs="+", help="test files or ids to run instead of each mutation's selection")
    parser.add_argument("--baseline", action="store_true", help="first run the unmutated copy, which must pass")
    arguments = parser.parse_args()
    names = [arguments.only] if arguments.only else list(MUTATIONS)
    selections = {name: arguments.tests or TESTS[name] for name in names}

    rows = []
    if arguments.baseline:
        union = list(dict.fromkeys(test for name in names for test in selections[name]))
        rows.append(check(None, union))
        if rows[-1][5]:
            sys.exit(f"the unmutated copy fails: {rows[-1][3]}")
    rows += [check(name, selections[name]) for name in names]

    header = ("mutation", "file edited", "tests run", "first failing test", "s")
    table = [header] + [(*row[:4], f"{row[4]:.0f}") for row in rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(header))]
    for row in table:
        print("  ".join(cell.ljust(width) for cell, width in zip(row, widths)).rstrip())
    missed = [row[0] for row in rows if row[0] != "baseline" and not row[6]]
    if missed:
        print("NOT CAUGHT:", ", ".join(missed))
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
