"""Any kernel on dask arrays, block by block (dask is an optional extra: imported when called).

An element-wise kernel takes dask arrays as it is (the ufunc protocol: ``frontwheel.ground_camber(a, ...)``
of a dask array is a dask array).  A kernel with points or matrices has fixed core dimensions in its
signature (``(),(),()->(3,3)``), which dask's ``apply_gufunc`` does not read; :func:`apply_gufunc` names
them for it, so that every kernel, of either build, runs the same way.
"""
from __future__ import annotations

import re

__all__ = ["apply_gufunc"]


def _named(signature: str):
    """A gufunc signature with fixed sizes, as dask reads it: each fixed size a dimension of its own name,
    and the output's sizes.  "(),(3)->(3,3)" -> "(),(d0)->(d1,d2)", {"d1": 3, "d2": 3}."""
    sizes, count = {}, iter(range(10**6))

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
    axis (3) must be one chunk.  ``kwargs`` go to ``dask.array.apply_gufunc`` (``output_dtypes``, ...)."""
    import dask.array as da

    if kernel.signature is None:  # element-wise: the ufunc protocol does it
        return kernel(*args, **kwargs)
    signature, sizes = _named(kernel.signature)
    return da.apply_gufunc(kernel, signature, *args, output_sizes=sizes, output_dtypes=float, **kwargs)
