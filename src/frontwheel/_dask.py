"""dask (an optional extra, imported when called): any kernel on dask arrays, block by block, and the graph of a
closure solve.

An element-wise kernel takes dask arrays as it is (the ufunc protocol: ``frontwheel.ground_camber(a, ...)``
of a dask array is a dask array).  A kernel with points or matrices has fixed core dimensions in its
signature (``(),(),()->(3,3)``), which dask's ``apply_gufunc`` does not read; :func:`apply_gufunc` names
them for it, so that every kernel, of either build or of ``frontwheel.numpy``, runs the same way.
:func:`closure_graph` is what :func:`frontwheel.closure.solve` builds for inputs of which one is a dask array.
"""
from __future__ import annotations

import itertools
import math
import re

import numpy as np

from frontwheel import _ufuncs

__all__ = ["apply_gufunc", "closure_graph", "is_dask"]


def _named(signature: str):
    """A gufunc signature with fixed sizes, as dask reads it: each fixed size a dimension of its own name,
    and the output's sizes.  "(),(3)->(3,3)" -> "(),(d0)->(d1,d2)", {"d1": 3, "d2": 3}."""
    sizes, count = {}, itertools.count()

    def name(m):
        key = f"d{next(count)}"
        sizes[key] = int(m.group(0))
        return key

    ins, out = signature.split("->")
    ins, out = re.sub(r"\d+", name, ins), re.sub(r"\d+", name, out)
    return f"{ins}->{out}", {k: v for k, v in sizes.items() if k in out}


def apply_gufunc(kernel, *args, **kwargs):
    """``kernel(*args)`` for dask arrays (any of ``args``; the others NumPy arrays or numbers): a dask array,
    one task per block of the broadcast inputs, the kernel's own values when computed.  A point input's last
    axis (3) must be one chunk.  ``kwargs`` go to ``dask.array.apply_gufunc`` (e.g. ``allow_rechunk``)."""
    import dask.array as da
    from dask.array.core import unify_chunks

    # a kernel of frontwheel.numpy (a Python function) has the compiled kernel's signature
    ufunc = kernel if hasattr(kernel, "signature") else getattr(_ufuncs, kernel.__name__)
    if ufunc.signature is None:  # element-wise (which the ufunc protocol does too)
        signature, sizes = ",".join(["()"] * ufunc.nin) + "->()", {}
    else:
        signature, sizes = _named(ufunc.signature)
    # the arrays as dask arrays, their loop dimensions chunked alike (as the ufunc protocol does it): each
    # argument's loop axes named from the right, its core axes its own
    cores = [len([d for d in group.split(",") if d.strip()])
             for group in re.findall(r"\(([^)]*)\)", signature.split("->")[0])]
    args = [da.asarray(a) if getattr(a, "ndim", 0) > 0 else a for a in args]
    loop = max([a.ndim - c for a, c in zip(args, cores) if isinstance(a, da.Array)], default=0)
    pairs = []
    for k, (a, c) in enumerate(zip(args, cores)):
        if isinstance(a, da.Array):
            pairs += [a, tuple(f"loop{loop - a.ndim + c + j}" for j in range(a.ndim - c))
                      + tuple(f"core{k}_{j}" for j in range(c))]
    if pairs:
        _, unified = unify_chunks(*pairs, warn=False)
        it = iter(unified)
        args = [next(it) if isinstance(a, da.Array) else a for a in args]
    kwargs.setdefault("output_dtypes", float)
    kwargs["output_sizes"] = {**sizes, **kwargs.get("output_sizes", {})}
    return da.apply_gufunc(kernel, signature, *args, **kwargs)


def is_dask(x):
    """x is a dask collection (it has a task graph), so a solve builds a graph rather than computing."""
    return hasattr(x, "__dask_graph__") and callable(x.__dask_graph__) and x.__dask_graph__() is not None


def closure_graph(solve, g, travel, steering, side, options):
    """The fields of ``solve(g, travel, steering, side, **options)`` (:func:`frontwheel.closure.solve`) of inputs of
    which one at least is a dask array, as dask arrays: {name: array}.  The graph has one layer of tasks, a solve per
    block of the broadcast inputs, and one layer per field taking that field from each block's solve (so that it
    grows with the blocks by a task per field, not a layer)."""
    import dask
    import dask.array as da
    from dask.highlevelgraph import HighLevelGraph

    for x in (travel, steering, side):
        if is_dask(x) and any(math.isnan(c) for axis in x.chunks for c in axis):
            raise ValueError("closure.solve needs the dask inputs' chunk sizes: call .compute_chunk_sizes() first")
    t, s, u = da.broadcast_arrays(*(da.asarray(x).astype(np.float64) for x in (travel, steering, side)))
    probe = solve(g, 0.0, 0.0, 1.0, **{**options, "jobs": 1})  # the fields, their dtypes and per-state shapes
    token = dask.base.tokenize(g, t, s, u, options)
    solved = f"frontwheel-closure-{token}"
    blocks = list(np.ndindex(*t.numblocks))
    layer = {(solved, *k): (_solve_block, solve, g, (t.name, *k), (s.name, *k), (u.name, *k), options) for k in blocks}
    graph = HighLevelGraph.from_collections(solved, layer, dependencies=[t, s, u])
    fields = {}
    for name, f in probe.fields.items():
        f = np.asarray(f)
        dtype = object if name == "reason" else f.dtype
        key = f"frontwheel-closure-{name}-{token}"
        extra = tuple((w,) for w in f.shape)  # a point's 3, one chunk
        tail = (0,) * f.ndim
        g_field = HighLevelGraph({**graph.layers, key: {(key, *k, *tail): (_field, (solved, *k), name) for k in blocks}},
                                 {**graph.dependencies, key: {solved}})
        fields[name] = da.Array(g_field, key, t.chunks + extra, dtype=dtype, meta=np.empty((0,) * (t.ndim + f.ndim), dtype))
    return fields


def _solve_block(solve, g, travel, steering, side, options):
    """One task of a closure graph: the fields of solve() of one block, each an array of its own (not a view of
    the block's whole output, which a persisted field would otherwise keep alive)."""
    c = solve(g, travel, steering, side, **options)
    return {name: np.array(f, dtype=object if name == "reason" else None) for name, f in c.fields.items()}


def _field(part, name):
    return part[name]
