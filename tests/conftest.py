"""Test-suite set-up shared by every tier, and the quick workflow run of the workflow tier."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

# Numba's on-disk cache lives under .cache/ (git-ignored), as in the workflow.
os.environ.setdefault("NUMBA_CACHE_DIR", str(REPO / ".cache" / "numba"))


def missing_tools(*tools):
    """The tools of ``tools`` that are not on PATH. .ci/run installs every tool the suite uses,
    so under CI (CI set) a missing one is a failure of the set-up, never a reason to skip."""
    missing = [tool for tool in tools if shutil.which(tool) is None]
    if missing and os.environ.get("CI"):
        raise RuntimeError(f"CI lacks {missing}: .ci/run should have installed them")
    return missing


def _debian_packages(section):
    """The packages of envs/debian.txt listed under the comment line that mentions ``section``."""
    packages, inside = [], False
    for line in (REPO / "envs" / "debian.txt").read_text().splitlines():
        if line.startswith("#"):
            inside = section in line
        elif inside and line.strip():
            packages.append(line.strip())
    return packages


def requires(tools, what, section):
    """Skip marker for a test that needs the system ``tools``: skipped, with the reason and the
    install line, where one is missing (outside CI, see :func:`missing_tools`)."""
    missing = missing_tools(*tools)
    install = "sudo apt-get install " + " ".join(_debian_packages(section))
    return pytest.mark.skipif(bool(missing), reason=f"{what} not installed (no {', '.join(missing)} on PATH): "
                                                    f"{install}")


TEX_TOOLS = ("latexmk", "pdflatex")
SLURM_TOOLS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scontrol")
requires_tex = requires(TEX_TOOLS, "TeX Live", "TeX Live")
requires_slurm = requires(SLURM_TOOLS, "SLURM", "SLURM")

EBML_MAGIC = b"\x1a\x45\xdf\xa3"  # the first bytes of every Matroska/WebM file


def codec_of(path):
    """(document type, codec id) named in a WebM file's header, e.g. ("webm", "V_VP9")."""
    head = path.read_bytes()[:4096]
    assert head.startswith(EBML_MAGIC), f"{path} is not a Matroska/WebM file"
    doctype = "webm" if b"webm" in head else "matroska"
    codec = next((c for c in ("V_VP9", "V_VP8", "V_AV1", "V_MPEG4/ISO/AVC") if c.encode() in head), None)
    return doctype, codec


COPIED = ["Snakefile", "config", "envs", "workflow", "paper"]


def snakemake(*arguments, cwd, env=None):
    return subprocess.run([sys.executable, "-m", "snakemake", *arguments], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=3600)


def path_without(tools, shadow):
    """A PATH on which none of ``tools`` is found: each folder of the current PATH that holds
    one is replaced by ``shadow``/<k>, a folder of links to everything else in it."""
    folders = []
    for k, folder in enumerate(os.environ.get("PATH", "").split(os.pathsep)):
        if folder and any((Path(folder) / tool).exists() for tool in tools):
            copy = Path(shadow) / str(k)
            copy.mkdir(parents=True)
            for entry in Path(folder).iterdir():
                if entry.name not in tools:
                    (copy / entry.name).symlink_to(entry)
            folder = str(copy)
        folders.append(folder)
    return os.pathsep.join(folders)


#: the rules made in a loop, one per batch of cells (workflow/rules/video.smk), named
#: <family>_<condition>_<batch>
BATCH_RULES = re.compile(r"^(synthesise_videos|track_videos)_\w+_\d{3}$")


def job_counts(dry_run_output):
    """{rule: job count} from the "Job stats" table of a dry run; the batch rules of a
    family (:data:`BATCH_RULES`) counted together under the family's name."""
    table = dry_run_output.split("Job stats:")[1].split("total")[0]
    counts = {}
    for name, count in re.findall(r"^(\w+)\s+(\d+)\s*$", table, re.MULTILINE):
        family = BATCH_RULES.match(name)
        key = family.group(1) if family else name
        counts[key] = counts.get(key, 0) + int(count)
    return counts


def copy_workflow(destination):
    """Copy the workflow's own files (no results) into ``destination``; returns it."""
    destination.mkdir(parents=True, exist_ok=True)
    for name in COPIED:
        source = REPO / name
        if source.is_dir():
            shutil.copytree(source, destination / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy2(source, destination / name)
    return destination


@pytest.fixture(scope="session")
def quick_run(tmp_path_factory):
    """A copy of the workflow after ``snakemake all --cores 2 --configfile config/quick.yaml``
    (``--configfile`` takes several files, so the target goes first)."""
    root = copy_workflow(tmp_path_factory.mktemp("workflow"))
    run = snakemake("all", "--cores", "2", "--configfile", "config/quick.yaml", cwd=root)
    assert run.returncode == 0, run.stderr[-4000:]
    return root


@pytest.fixture
def frame_margin_um():
    """margin(cell, imaging): the least distance (µm) from a synthetic cell to its image's border
    over its video, negative where it leaves the frame."""
    from leishsim.video.synth import cell_bounds_um, frame_limits_um

    def margin(cell, imaging):
        x_min, x_max, y_min, y_max = cell_bounds_um(cell, imaging)
        left, right, top, bottom = frame_limits_um(imaging)
        return min(x_min - left, right - x_max, y_min - top, bottom - y_max)

    return margin
