"""The tested environment is pinned once, and its conda twin names the same pins."""

import re

import yaml

from conftest import REPO

REQUIRED = {"snakemake", "numpy", "scipy", "numba", "pandas", "pyarrow", "matplotlib",
            "opencv-python-headless", "pytest"}


def pins_of(lines):
    pins = {}
    for line in lines:
        line = line.split("#")[0].strip()
        if line:
            match = re.fullmatch(r"([A-Za-z0-9_.\-]+)==([A-Za-z0-9_.\-]+)", line)
            assert match, f"not an exact pin: {line!r}"
            pins[match[1].lower()] = match[2]
    return pins


def test_requirements_pin_every_dependency_exactly():
    pins = pins_of((REPO / "envs" / "requirements.txt").read_text().splitlines())
    assert REQUIRED <= set(pins)
    assert pins["snakemake"].startswith("9.")


def test_conda_twin_names_the_same_pins():
    requirements = pins_of((REPO / "envs" / "requirements.txt").read_text().splitlines())
    environment = yaml.safe_load((REPO / "envs" / "leishsim.yaml").read_text())
    pip_section = next(d["pip"] for d in environment["dependencies"] if isinstance(d, dict))
    assert pins_of(pip_section) == requirements
    assert "python=3.11" in environment["dependencies"]


def test_debian_list_holds_the_tex_packages_the_manuscript_error_names():
    from leishsim.manuscript import TEX_PACKAGES

    listed = [line.strip() for line in (REPO / "envs" / "debian.txt").read_text().splitlines()
              if line.strip() and not line.startswith("#")]
    assert set(TEX_PACKAGES) <= set(listed)
