"""The import closure of a script within the package, on a small package made for the test."""

import hashlib

import pytest

from leishsim.import_closure import closure_sha256, import_closure


@pytest.fixture
def package(tmp_path):
    """leishsim/ with a subpackage a/ (x, y, z), a module b and an unused module c."""
    root = tmp_path / "leishsim"
    files = {
        "__init__.py": "",
        "a/__init__.py": "from .x import f\n",
        "a/x.py": "import numpy\n\ndef f():\n    from leishsim import b\n    return b\n",
        "a/y.py": "from . import z\n",
        "a/z.py": "",
        "b.py": "import os\n",
        "c.py": "",
    }
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


def closure(package, script_text, tmp_path):
    script = tmp_path / "script.py"
    script.write_text(script_text)
    return {str(path.relative_to(package)) for path in import_closure(script, package)}


def test_a_module_brings_its_packages_and_what_they_import(package, tmp_path):
    # a/__init__ imports x (relative), x imports b inside a function
    assert closure(package, "from leishsim.a import f\n", tmp_path) == {"__init__.py", "a/__init__.py", "a/x.py",
                                                                        "b.py"}


def test_a_submodule_imported_from_its_package_and_a_relative_import_in_it(package, tmp_path):
    assert closure(package, "from leishsim.a import y\n", tmp_path) == {"__init__.py", "a/__init__.py", "a/x.py",
                                                                        "b.py", "a/y.py", "a/z.py"}


def test_other_packages_and_unused_modules_are_left_out(package, tmp_path):
    assert closure(package, "import os\nimport leishsim.b\n", tmp_path) == {"__init__.py", "b.py"}
    assert closure(package, "import numpy\n", tmp_path) == set()


def test_a_relative_import_outside_the_package_is_an_error(package, tmp_path):
    with pytest.raises(ValueError, match="relative import outside"):
        closure(package, "from . import b\n", tmp_path)


def test_the_code_of_a_script_is_the_hash_of_each_file_of_its_closure_and_changes_with_one(package, tmp_path):
    script = tmp_path / "script.py"
    script.write_text("import leishsim.b\n")
    code = closure_sha256(script, package, tmp_path)
    assert code == {"leishsim/__init__.py": hashlib.sha256(b"").hexdigest(),
                    "leishsim/b.py": hashlib.sha256(b"import os\n").hexdigest()}
    (package / "c.py").write_text("# not imported\n")
    assert closure_sha256(script, package, tmp_path) == code
    (package / "b.py").write_text("import os  # edited\n")
    assert closure_sha256(script, package, tmp_path)["leishsim/b.py"] != code["leishsim/b.py"]
