"""A cache of derivations by input hash: a result kept on disk under the hash of everything that can change it.

The equations of motion's straight-line programs take half a minute of SymPy to build and are needed by every
process that imports the kernel specs (``python -m derive``, each test worker).  ``cached(name, build, inputs)``
returns ``build()``'s result, kept in ``.cache/derive/`` (or FRONTWHEEL_DERIVE_CACHE_DIR) under a key made of the
Python and SymPy versions and ``inputs``: the caller's statement of everything the result depends on (by default
the contents of every source file of ``derive/``).  A change to any of them builds it anew, and the result is the
same either way (the tests and ``python -m derive --check`` compare generated/ as always).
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


def sources(*paths) -> list[bytes]:
    """The contents of derive's source files ``paths`` (relative to derive/; none: every one), for a key."""
    files = sorted(ROOT.rglob("*.py")) if not paths else [ROOT / p for p in paths]
    return [str(p.relative_to(ROOT)).encode() + b"\0" + p.read_bytes() for p in files]


def _key(inputs) -> str:
    h = hashlib.sha256(f"{sys.version_info[:3]} {sympy.__version__}".encode())
    for part in sources() if inputs is None else inputs:
        h.update(hashlib.sha256(part if isinstance(part, bytes) else str(part).encode()).digest())
    return h.hexdigest()[:20]


def cached(name: str, build, inputs=None):
    if os.environ.get("FRONTWHEEL_DERIVE_CACHE") == "0":
        return build()
    path = Path(os.environ.get("FRONTWHEEL_DERIVE_CACHE_DIR") or CACHE) / f"{name}-{_key(inputs)}.pickle"
    try:
        with open(path, "rb") as f:
            return pickle.load(f)
    except (OSError, EOFError, pickle.UnpicklingError):
        pass
    value = build()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        with open(tmp, "wb") as f:
            pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)  # whole or not at all: a reader never sees half a file
    except OSError:
        pass  # a read-only tree: derived every time
    return value
