"""The runtime's modules import only downward: the data model below its file formats and the paper's
description, those below the Corner, the Corner below the closure, the closure below the loads, the command line
on top; no cycle, counting the imports made inside functions."""
import ast
from pathlib import Path

import frontwheel

SRC = Path(frontwheel.__file__).resolve().parent
ROOT = "frontwheel"  # the package itself: the compiled kernels (fw.closure_outputs, ...), which any module may use

# Lowest first; a module may import only modules of the layers before its own.
LAYERS = [
    ["frontwheel._startup", "frontwheel._equations", "frontwheel.numpy", "frontwheel.fast", "frontwheel._csvfmt"],
    ["frontwheel._dask"],
    ["frontwheel.hardpoints"],
    ["frontwheel.io._files", "frontwheel.paper", "frontwheel._fields"],
    ["frontwheel.io.chrono", "frontwheel.io.toml", "frontwheel._linkage"],
    ["frontwheel.io.examples", "frontwheel.model"],
    ["frontwheel.io"],
    ["frontwheel.geometry", "frontwheel.closure"],
    ["frontwheel.loads"],
    ["frontwheel.motion"],
    ["frontwheel.cli"],
    ["frontwheel.__main__"],
]
# what the package itself imports when it is imported (it may import nothing above these)
ROOT_IMPORTS = {"frontwheel._startup", "frontwheel._equations", "frontwheel._dask"}


def _name(path):
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join([ROOT, *parts])


def _modules():
    return {_name(p): p for p in SRC.rglob("*.py") if "_generated" not in p.parts and "data" not in p.parts}


def _imports(path, known):
    """The frontwheel modules a source file imports, anywhere in it (inside functions too)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in known else node.module for a in node.names]
        else:
            continue
        out |= {n for n in names if n in known}
    return out


def test_every_module_of_the_runtime_has_its_layer():
    placed = [m for layer in LAYERS for m in layer]
    assert len(placed) == len(set(placed))
    assert set(_modules()) - {ROOT} == set(placed), "place a new module in LAYERS"


def test_the_runtime_imports_only_downward():
    modules = _modules()
    rank = {m: k for k, layer in enumerate(LAYERS) for m in layer}
    wrong = []
    for name, path in modules.items():
        for dep in _imports(path, modules) - {name}:
            if name == ROOT:
                if dep not in ROOT_IMPORTS:
                    wrong.append(f"{name} -> {dep}")
            elif dep != ROOT and rank[dep] >= rank[name]:
                wrong.append(f"{name} -> {dep}")
    assert not wrong, wrong
