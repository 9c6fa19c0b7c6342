"""Any kernel on dask arrays, block by block (dask is an optional extra: imported when called).

An element-wise kernel takes dask arrays as it is (the ufunc protocol: ``frontwheel.ground_camber(a, ...)``
of a dask array is a dask array).  A kernel with points or matrices has fixed core dimensions in its
signature (``(),(),()->(3,3)``), which dask's ``apply_gufunc`` does not read; :func:`apply_gufunc` names
them for it, so that every kernel, of either build or of ``frontwheel.numpy``, runs the same way.
"""
from __future__ import annotations

import itertools
import re

from frontwheel import _ufuncs

__all__ = ["apply_gufunc"]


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
