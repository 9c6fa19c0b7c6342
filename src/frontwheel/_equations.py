"""``frontwheel.equations``: the audit record of each equation, read-only."""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from frontwheel._generated.registry import EQUATIONS


@dataclass(frozen=True)
class Equation:
    """One equation of Irie & Ueda (1967) as the audit left it (see generated/AUDIT.md)."""

    number: int
    title: str
    name: str
    kernel_names: tuple[str, ...]
    verdict: str
    printed_latex: dict
    derived_latex: dict
    ocr_fixes: tuple[str, ...]

    @property
    def kernels(self):
        import frontwheel

        return tuple(getattr(frontwheel, k) for k in self.kernel_names)

    @property
    def kernel(self):
        """The (first) compiled kernel implementing this equation."""
        ks = self.kernels
        return ks[0] if ks else None

    @property
    def latex(self) -> str:
        """The derived form's LaTeX (the one the kernels implement)."""
        return next(iter(self.derived_latex.values()))


class _Registry(Mapping):
    def __init__(self, records):
        self._by_number = {
            r["number"]: Equation(r["number"], r["title"], r["name"], tuple(r["kernels"]), r["verdict"],
                                  dict(r["printed_latex"]), dict(r["derived_latex"]), tuple(r["ocr_fixes"]))
            for r in records
        }

    def __getitem__(self, number):
        try:
            return self._by_number[number]
        except KeyError:
            have = sorted(self._by_number)
            raise KeyError(f"equation {number!r} is not in the registry (have {have[0]}..{have[-1]})") from None

    def __iter__(self):
        return iter(sorted(self._by_number))

    def __len__(self):
        return len(self._by_number)

    def __repr__(self):
        return f"<frontwheel.equations: {len(self)} equations>"


equations = _Registry(EQUATIONS)
