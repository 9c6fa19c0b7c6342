"""A cache of derivations by input hash: a result kept on disk under the hash of everything that can change it.

The equations of motion's straight-line programs take half a minute of SymPy to build and are needed by every
process that imports the kernel specs (``python -m derive``, each test worker).  ``cached(name, build)`` returns
``build()``'s result, kept in ``.cache/derive/`` under a key made of the Python and SymPy versions and the contents
of every source file of ``derive/``: any change to the derivations, the symbol table or SymPy builds it anew, and
the result is the same either way (the tests and ``python -m derive --check`` compare generated/ as always).
FRONTWHEEL_DERIVE_CACHE=0 turns it off.
"""
from __future__ import annotations

import hashlib
import os
import pickle
import sys
from pathlib import Path

import sympy

ROOT = Path(__file__).resolve().parent
CACHE = ROOT.parent / ".cache" / "derive"


def _key() -> str:
    h = hashlib.sha256(f"{sys.version_info[:3]} {sympy.__version__}".encode())
    for path in sorted(ROOT.rglob("*.py")):
        h.update(str(path.relative_to(ROOT)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:20]


def cached(name: str, build):
    if os.environ.get("FRONTWHEEL_DERIVE_CACHE") == "0":
        return build()
    path = CACHE / f"{name}-{_key()}.pickle"
    try:
        with open(path, "rb") as f:
            return pickle.load(f)
    except (OSError, EOFError, pickle.UnpicklingError):
        pass
    value = build()
    try:
        CACHE.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        with open(tmp, "wb") as f:
            pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)  # whole or not at all: a reader never sees half a file
    except OSError:
        pass  # a read-only tree: derived every time
    return value
