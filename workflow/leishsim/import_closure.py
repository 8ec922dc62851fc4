"""The package modules a Python file depends on: its import closure within ``leishsim``.

The workflow gives each rule, as a parameter, the SHA-256 of every package source its
script imports, directly or through other package modules (:func:`closure_sha256`), so
that editing a module reruns exactly the rules whose results it can change (Snakemake
reruns a job whose parameters changed; ``workflow/rules/common.smk``). The closure is read
from the source text with :mod:`ast`, nothing is imported or executed:

- ``import leishsim.a.b`` and ``from leishsim.a.b import name`` depend on ``leishsim/a/b``
  (a module ``b.py`` or a package ``b/__init__.py``) and on every package above it,
  whose ``__init__.py`` runs first; ``from leishsim.a import b`` also on ``leishsim/a/b``
  when ``b`` is a submodule;
- relative imports (``from .mesh import TriangleMesh``) are resolved against the importing
  module's package;
- imports anywhere in a file count, also those inside functions, since they run when the
  function does. Imports of other packages are ignored.
"""

import ast
import hashlib
from functools import lru_cache
from pathlib import Path

PACKAGE_NAME = "leishsim"


def module_file(package_root, module):
    """The file of the dotted ``module`` under ``package_root`` (the folder ``leishsim/``),
    or None if the package has no such module."""
    parts = module.split(".")[1:]
    base = Path(package_root).joinpath(*parts)
    for candidate in (base.with_suffix(".py") if parts else None, base / "__init__.py"):
        if candidate is not None and candidate.is_file():
            return candidate
    return None


def _module_name(package_root, path):
    """Dotted name of a package file: leishsim/a/b.py -> leishsim.a.b, leishsim/a/__init__.py -> leishsim.a."""
    relative = Path(path).resolve().relative_to(Path(package_root).resolve()).with_suffix("")
    parts = [PACKAGE_NAME, *relative.parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imported_modules(path, importer=None):
    """Dotted names of the ``leishsim`` modules that the file at ``path`` imports.

    ``importer`` is the file's own dotted name (for a package ``__init__``, the package's
    name), needed to resolve relative imports; None for a file outside the package.
    ``from package import name`` yields both ``package`` and ``package.name``: which of them
    is a module is decided by :func:`import_closure`.
    """
    return list(_modules_in_source(Path(path).read_text(), str(path), Path(path).name == "__init__.py", importer))


@lru_cache(maxsize=None)  # keyed by the text itself: the workflow asks once per rule, for the same files
def _modules_in_source(text, filename, is_package, importer):
    modules = []
    for node in ast.walk(ast.parse(text, filename=filename)):
        if isinstance(node, ast.Import):
            modules.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if importer is None:
                    raise ValueError(f"{filename}: relative import outside the {PACKAGE_NAME} package")
                anchor = importer.split(".")
                anchor = anchor if is_package else anchor[:-1]
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([node.module] if node.module else []))
            else:
                base = node.module
            modules.append(base)
            modules.extend(f"{base}.{alias.name}" for alias in node.names if alias.name != "*")
    return tuple(m for m in modules if m == PACKAGE_NAME or m.startswith(PACKAGE_NAME + "."))


def import_closure(path, package_root):
    """Every file of the package under ``package_root`` that importing (or running) the
    Python file at ``path`` executes: sorted list of paths.

    Each module brings the ``__init__.py`` of every package above it. A name imported
    from the package that is neither a module nor defined there is left to Python to
    report at run time.
    """
    package_root = Path(package_root)
    inside = Path(path).resolve().is_relative_to(package_root.resolve())
    pending = [(Path(path), _module_name(package_root, path) if inside else None)]
    closure = set()
    while pending:
        source, name = pending.pop()
        for module in imported_modules(source, name):
            parts = module.split(".")
            for depth in range(1, len(parts) + 1):
                prefix = ".".join(parts[:depth])
                found = module_file(package_root, prefix)
                if found is not None and found not in closure:
                    closure.add(found)
                    pending.append((found, prefix))
    return sorted(closure)


def closure_sha256(path, package_root, relative_to):
    """{file of :func:`import_closure`, as a path relative to ``relative_to``: SHA-256 of its
    bytes}, in the closure's order: the identity of the code that running ``path`` executes.
    """
    return {str(Path(source).relative_to(relative_to)): hashlib.sha256(Path(source).read_bytes()).hexdigest()
            for source in import_closure(path, package_root)}
