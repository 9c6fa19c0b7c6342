"""The printed equations as data: verbatim OCR blocks plus named OCR fixes.

A record never holds a retyped equation.  It holds the OCR text exactly as
it stands in ``irie-ueda-1967.txt`` (tests prove every block is a substring
of the paper file), the list of named fixes that repair OCR damage, each
with a category, an asserted count and a reason, and regular expressions
that pull each printed *form* (a factor product, an expanded matrix, one
side of a relation) out of the repaired text.  The LaTeX of each form is
then converted to SymPy by :mod:`derive.paper.latex`, so what the audit
report shows is exactly what was compared.

A disagreement that is not OCR damage is never "fixed" here: it is an
erratum, recorded with its corrected form (``Printed.errata``).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Callable

CATEGORIES = ("glyph", "subscript", "bracket", "layout", "lost-text")


class FixError(ValueError):
    """A fix did not apply the asserted number of times."""


@dataclass(frozen=True)
class OcrFix:
    """One named repair of OCR damage.

    Either a literal replacement ``old -> new`` (applied to every
    occurrence; the number of occurrences must equal ``count``), or a
    ``transform(text) -> (text, n)`` for a layout repair that is not a
    string substitution (``n`` must equal ``count``).
    """

    name: str
    category: str
    count: int
    reason: str
    old: str = ""
    new: str = ""
    transform: Callable[[str], tuple[str, int]] | None = None
    describe: str = ""  # for transforms: what the rewrite does, for the report

    def __post_init__(self):
        if self.category not in CATEGORIES:
            raise ValueError(f"fix {self.name!r}: category {self.category!r} is not one of {CATEGORIES}")
        if (self.transform is None) == (not self.old):
            raise ValueError(f"fix {self.name!r}: give either old/new or a transform")

    def apply(self, text: str) -> str:
        if self.transform is not None:
            new_text, n = self.transform(text)
        else:
            n = text.count(self.old)
            new_text = text.replace(self.old, self.new)
        if n != self.count:
            raise FixError(f"fix {self.name!r} applies {n} times, record asserts {self.count}")
        return new_text

    def summary(self) -> str:
        if self.transform is not None:
            return self.describe
        return f"{self.old!r} -> {self.new!r}"


@dataclass(frozen=True)
class Erratum:
    """The paper's own error: printed form (after OCR fixes) vs its definitions."""

    form: str  # which printed form is wrong
    corrected_latex: str
    explanation: str


@dataclass(frozen=True)
class Printed:
    """One numbered equation as printed."""

    number: int
    title: str
    blocks: tuple[str, ...]  # verbatim OCR text, each a substring of the paper file
    forms: tuple[tuple[str, str], ...]  # (form name, regex over the fixed text: one group, or one per side)
    fixes: tuple[OcrFix, ...] = ()
    errata: tuple[Erratum, ...] = ()
    note: str = ""

    @property
    def verbatim(self) -> str:
        return "\n".join(self.blocks)

    def fixed_text(self, skip: str | None = None) -> str:
        """The blocks with every fix applied (or every fix but ``skip``)."""
        text = self.verbatim
        for fix in self.fixes:
            if fix.name != skip:
                text = fix.apply(text)
        return text

    def form_latex(self, skip: str | None = None) -> dict[str, str]:
        """LaTeX of each printed form, after the fixes."""
        text = self.fixed_text(skip)
        out = {}
        for name, pattern in self.forms:
            m = re.search(pattern, text, flags=re.S)
            if m is None:
                raise ValueError(f"({self.number}): form {name!r} not found by {pattern!r}")
            # a form of a chained equality a = b = c is pieced together from its parts: one group per side
            out[name] = " = ".join(g.strip() for g in m.groups())
        return out


# --- helpers shared by the records -------------------------------------------------

def regroup_column(rows_per_column: int, columns: int):
    """Layout fix: a matrix printed as one column, listed column by column.

    Returns a transform that rewrites the first ``bmatrix`` holding
    ``rows_per_column * columns`` one-entry rows into a
    ``rows_per_column x columns`` matrix; its count is the number of entries moved.
    """

    def transform(text: str) -> tuple[str, int]:
        m = re.search(r"\\begin\{bmatrix\}(.*?)\\end\{bmatrix\}", text, flags=re.S)
        if m is None:
            return text, 0
        entries = [e.strip() for e in m.group(1).split(r"\\")]
        if len(entries) != rows_per_column * columns or any("&" in e for e in entries):
            return text, 0
        rows = [
            " & ".join(entries[c * rows_per_column + r] for c in range(columns))
            for r in range(rows_per_column)
        ]
        body = r" \begin{bmatrix} " + r" \\ ".join(rows) + r" \end{bmatrix}"
        return text[: m.start()] + body.strip() + text[m.end():], len(entries)

    return transform


def all_records() -> tuple[Printed, ...]:
    from derive.paper import frames, geometry

    records = frames.RECORDS + geometry.RECORDS
    numbers = [r.number for r in records]
    if len(set(numbers)) != len(numbers):
        raise ValueError("duplicate equation numbers in derive/paper")
    return tuple(sorted(records, key=lambda r: r.number))
