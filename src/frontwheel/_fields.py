"""Named fields over a run's states: the one base of the results (:class:`frontwheel.closure.Closure`,
:class:`frontwheel.loads.Loads`), which add only what is theirs (their OUTPUTS, what they are of)."""
from __future__ import annotations

import numpy as np

from frontwheel._dask import is_dask

__all__ = ["Fields"]


class Fields:
    """Named arrays over the states of a run, each by attribute (``r.camber``) or by item (``r["camber"]``);
    ``keys()`` names them, in the order of ``OUTPUTS``; ``describe(name)`` says what a field is (its unit, body and
    convention: ``OUTPUTS[name]``).  A lazy field (``lazy``: name -> a function of nothing) is computed when first
    asked for, and kept.  ``corner``: the :class:`frontwheel.model.Corner` the states are of (None if not known),
    ``geometry`` its hardpoints.  A result pickles and copies with every field, the lazy ones computed first (and
    its corner, which is not built again); :meth:`compute` computes its dask fields together."""

    OUTPUTS: dict = {}  # name -> what it is: its unit, body and convention
    WHAT = "output"  # a field's kind, as a missing one's error names it

    def __init__(self, fields, corner=None, lazy=None):
        self.fields, self.corner, self._lazy = fields, corner, dict(lazy or {})

    @property
    def geometry(self):
        """The hardpoints (a DoubleWishbone) of the corner the states are of (None if not known)."""
        return None if self.corner is None else self.corner.hardpoints

    @classmethod
    def describe(cls, name: str) -> str:
        return cls.OUTPUTS[name]

    def _field(self, name):
        if name not in self.fields and name in self._lazy:
            self.fields[name] = self._lazy.pop(name)()
        return self.fields[name]

    def __getattr__(self, name):
        if name.startswith("__") or "_lazy" not in self.__dict__:  # (copy and pickle look up dunders before fields exist)
            raise AttributeError(name)
        try:
            return self._field(name)
        except KeyError:
            raise AttributeError(f"no {self.WHAT} {name!r}; have {sorted(self.keys())}") from None

    def __getitem__(self, name):
        return self._field(name)

    def keys(self):
        have = self.fields.keys() | self._lazy.keys()
        order = [name for name in self.OUTPUTS if name in have] + sorted(have - self.OUTPUTS.keys())
        return dict.fromkeys(order).keys()

    def _set(self, name, value):
        """Field ``name`` is ``value`` (a lazy one of that name dropped)."""
        self._lazy.pop(name, None)
        self.fields[name] = value

    def __getstate__(self):
        for name in list(self._lazy):  # (a lazy field is a closure over the solve's arrays: not picklable)
            if name in self.fields:
                del self._lazy[name]
            else:
                self._field(name)
        return dict(self.__dict__)

    def __repr__(self):
        of = f" of {self.corner.name!r}" if self.corner is not None else ""
        shape = f", states {np.shape(self.fields['ok'])}" if "ok" in self.fields else ""
        return f"<{type(self).__name__}{of}: {len(self.keys())} fields{shape}>"

    def compute(self, **kwargs):
        """The result with every field a NumPy array: for a solve of dask arrays, all of its fields computed together
        (``dask.compute``, each block solved once; ``kwargs`` go to it, e.g. ``scheduler``); a result of NumPy arrays
        is returned as it is.  Scalar inputs give scalars, as in a NumPy solve."""
        lazy = [name for name, f in self.fields.items() if is_dask(f)]
        if not lazy:
            return self
        import dask

        done = dict(zip(lazy, dask.compute(*(self.fields[n] for n in lazy), **kwargs)))
        return type(self)(scalars({**self.fields, **done}), self.corner, self._lazy)


def scalars(fields):
    """Scalar inputs, scalar outputs: each 0-d field as its scalar (points stay (3,))."""
    return {name: (f[()] if np.ndim(f) == 0 else f) for name, f in fields.items()}
