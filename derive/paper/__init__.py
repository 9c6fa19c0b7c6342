"""The printed equations as data: verbatim OCR blocks plus named OCR fixes.

A record never holds a retyped equation.  It holds the OCR text exactly as
it stands in ``irie-ueda-1967.txt``, with the line number of each block
(``Printed.lines``: data, so that derive never needs the paper; tests prove
each block is exactly that line of the paper file), the list of named fixes that repair OCR damage, each
with a category, an asserted count and a reason, and regular expressions
that pull each printed *form* (a factor product, an expanded matrix, one
side of a relation) out of the repaired text.  The LaTeX of each form is
then converted to SymPy by :mod:`derive.paper.latex`, so what the audit
report shows is exactly what was compared.

Each fix also says how else the damaged text could be read (``OcrFix.alternative`` or
``alternative_transform``: the symbol the glyph looks like, a bracket placed the other way,
the other layout): the audit substitutes that reading and shows the comparison then fails,
by how much.  Where the damage is pure transcription, with no other reading that is a
symbol or an expression of the paper, the fix says which kind (``transcription``, one of
``TRANSCRIPTION``) and why (``alternative_reading``): its only evidence is then that the text
does not parse, or the form is not found, without it.

A disagreement that is not OCR damage is never "fixed" here: it is an
erratum, recorded with its corrected form (``Printed.errata``).

Nor is the paper's own notation: a spelling the text itself defines for a quantity (the list after (54)
names the knuckle arm GH's length l_U, which (17), (62) use for the upper arm) is read as the text defines it,
at the line that defines it (``Printed.notation``, ``Notation``): not an OCR fix, and not counted among them.

Record modules are discovered: every module of this package with a ``RECORDS``
tuple contributes its records (:func:`all_records`).
"""
from __future__ import annotations

import functools
import importlib
import pkgutil
import re
from dataclasses import dataclass, replace
from typing import Callable

CATEGORIES = ("glyph", "subscript", "bracket", "layout", "lost-text")

# Pure transcription damage, by kind: a fix with no alternative reading names one, and says why there is none.
TRANSCRIPTION = {
    "layout": "a line or page break of the display, or an invisible delimiter LaTeX needs at one: the pieces it "
              "separates are not equations of their own",
    "label": "the left side, which names the quantity the right side is claimed to equal, damaged where its text "
             "reads as no other quantity of the paper (a label that does is read so, and the right side compared "
             "with that quantity's derivation, which must fail)",
    "spelling": "a symbol's spelling that names no quantity of the paper, and whose glyph suggests none (a case, a "
                "nesting or a parenthesis of its subscript, a letter read as one that names nothing there)",
    "delimiter": "a bracket lost, doubled or misplaced at a break where no other placement gives an expression, or "
                 "where every other placement adds quantities of unlike units (units alone exclude it: the evidence "
                 "is dimensional, not a size)",
    "lost-text": "text lost that has one content it can have (the '= 0' of a balance)",
}


# verified: as printed; verified-after-ocr-fix: after the named OCR fixes; unstated-approximation: the printed form is
# the derived one with a term dropped that the paper does not say it drops (the size is measured); erratum: the
# printed form disagrees with its definitions, and a corrected form matches; definition: a law or definition, nothing
# to derive; lost: not in the source, what was printed is undetermined, and the project's reconstruction (shown as
# the project's) matches the derivation; undetermined: why is given.
VERDICTS = ("verified", "verified-after-ocr-fix", "unstated-approximation", "erratum", "definition", "lost",
            "undetermined")


class FixError(ValueError):
    """A fix did not apply the asserted number of times."""


@dataclass(frozen=True)
class OcrFix:
    """One named repair of OCR damage.

    Either a literal replacement ``old -> new`` (applied to every
    occurrence; the number of occurrences must equal ``count``), or a
    ``transform(text) -> (text, n)`` for a layout repair that is not a
    string substitution (``n`` must equal ``count``).

    The alternative reading of the damaged text: ``alternative`` (literal
    fixes: what ``old`` reads as if its glyph is taken for the other symbol
    it looks like) or ``alternative_transform`` (the other way to read a
    layout, or a repair placed elsewhere: a lost bracket closed at another
    place).  ``alternative_reading`` says in words what that reading is; with
    neither given, the damage is pure transcription: ``transcription`` names
    its kind (``TRANSCRIPTION``) and ``alternative_reading`` says why it has
    no other reading.
    """

    name: str
    category: str
    count: int
    reason: str
    old: str = ""
    new: str = ""
    transform: Callable[[str], tuple[str, int]] | None = None
    describe: str = ""  # for transforms: what the rewrite does, for the report
    alternative: str = ""
    alternative_transform: Callable[[str], tuple[str, int]] | None = None
    alternative_reading: str = ""
    transcription: str = ""  # with no alternative: the kind of pure transcription damage (TRANSCRIPTION)
    # a label (the left side) whose damaged text reads as another quantity of the paper: the number of the equation
    # whose derivation gives that quantity (its forms of the same names); the right side compared with it must fail
    label_as: int = 0
    # a misplaced delimiter whose other placement (``alternative_transform``) units alone exclude: it is substituted
    # and must add quantities of unlike units; the fix is then delimiter damage, its evidence dimensional
    dimensional: bool = False

    def __post_init__(self):
        if self.category not in CATEGORIES:
            raise ValueError(f"fix {self.name!r}: category {self.category!r} is not one of {CATEGORIES}")
        if (self.transform is None) == (not self.old):
            raise ValueError(f"fix {self.name!r}: give either old/new or a transform")
        if self.dimensional and (self.category != "bracket" or self.alternative_transform is None):
            raise ValueError(f"fix {self.name!r}: a dimensional exclusion is of a bracket's other placement")
        if self.label_as and (self.alternative or self.alternative_transform is not None):
            raise ValueError(f"fix {self.name!r}: a label read as another quantity has no other alternative")
        if self.alternative and (self.transform is not None or self.alternative_transform is not None):
            raise ValueError(f"fix {self.name!r}: a literal alternative is for a literal fix, and one alternative only")
        if not self.alternative_reading:
            raise ValueError(f"fix {self.name!r}: say what the alternative reading is, or why there is none")
        if self.has_alternative == bool(self.transcription):
            raise ValueError(f"fix {self.name!r}: a fix has an alternative reading or is pure transcription, not both "
                             "or neither")
        if self.transcription and self.transcription not in TRANSCRIPTION:
            raise ValueError(f"fix {self.name!r}: transcription {self.transcription!r} is not one of "
                             f"{tuple(TRANSCRIPTION)}")

    @property
    def has_alternative(self) -> bool:
        return bool(self.alternative) or self.alternative_transform is not None or bool(self.label_as)

    def as_alternative(self) -> "OcrFix":
        """The same repair site read the other way (same ``old``, same count)."""
        if not self.has_alternative or self.label_as:
            raise ValueError(f"fix {self.name!r} has no alternative text: {self.alternative_reading}")
        if self.alternative_transform is not None:  # a layout read the other way, or a repair placed elsewhere
            return replace(self, old="", new="", transform=self.alternative_transform, describe=self.alternative_reading)
        return replace(self, new=self.alternative)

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

    def alternative_summary(self) -> str:
        if not self.has_alternative:
            return ""
        if self.label_as:
            return f"the left side read as the quantity ({self.label_as}) derives"
        if self.alternative_transform is not None:
            return self.alternative_reading
        if self.alternative == self.old:
            return f"{self.old!r}, as printed"
        return f"{self.old!r} -> {self.alternative!r}" if self.alternative else ""


def _changed_span(old: str, new: str) -> tuple[str, str, str, str]:
    """(common head, old core, new core, common tail) of a replacement, cut at LaTeX tokens
    (a control word or one character), so a mark shows just the glyphs that change."""
    a, b = re.findall(r"\\[A-Za-z]+|.", old, flags=re.S), re.findall(r"\\[A-Za-z]+|.", new, flags=re.S)
    i = 0
    while i < min(len(a), len(b)) and a[i] == b[i]:
        i += 1
    j = 0
    while j < min(len(a), len(b)) - i and a[len(a) - 1 - j] == b[len(b) - 1 - j]:
        j += 1
    return ("".join(a[:i]), "".join(a[i:len(a) - j]), "".join(b[i:len(b) - j]), "".join(a[len(a) - j:]))


@dataclass(frozen=True)
class Notation:
    """The paper's own notation: a spelling the text itself defines for a quantity, at ``line`` of
    irie-ueda-1967.txt, whose words ``quote`` (verbatim, a substring of that line) say so (``means``: what they
    say, and so what the spelling is).  Each occurrence of ``old`` (``count`` asserted) is read as the quantity's
    canonical spelling ``new``, before the OCR fixes.  It is not OCR damage, not an OCR fix and not counted among
    them: the text is read as the paper defines its symbols.  ``clash``: where the spelling is the symbol table's
    for another quantity (l_U, the upper arm's length in (17), (62), for the knuckle arm GH in (52), (53)), that
    quantity.  Where the OCR may have misread the spelling in the defining line too (c for e in §3), the text's
    definition still decides what it means; ``means`` says so."""

    name: str
    old: str
    new: str
    count: int
    line: int
    quote: str
    means: str
    clash: str = ""

    def apply(self, text: str) -> str:
        n = text.count(self.old)
        if n != self.count:
            raise FixError(f"notation {self.name!r} applies {n} times, record asserts {self.count}")
        return text.replace(self.old, self.new)

    def summary(self) -> str:
        return f"{self.old!r} -> {self.new!r}"


@dataclass(frozen=True)
class Erratum:
    """The printed form (after the OCR fixes) disagrees with its definitions.  The rule that tells it from OCR
    damage: an OCR fix repairs text that does not read (a spelling that names nothing in the paper, a glyph that
    reads as another symbol, a layout, a lost or misplaced delimiter, lost text); where the printed form reads, as
    it stands, as an expression of legible quantities of the table and a change of a legible token (a symbol, a
    prime, a subscript, a placed bracket) is what makes it agree, the change is one of the mathematics: an
    erratum, with the corrected form.  Its origin is the print, or, where ``ocr_possible`` says why the text
    cannot exclude that the OCR misread the glyph, the print or the OCR, undecided (only the scan can tell).

    The corrected form is given whole (``corrected_latex``) or as a rewrite of the printed form's LaTeX
    (``correction``, a transform ``text -> (text, n)`` like an OCR fix's, ``n`` equal to ``count``; ``describe``
    says what it changes), so that it follows the printed form wherever an OCR fix is read another way."""

    form: str  # which printed form is wrong
    corrected_latex: str = ""
    explanation: str = ""
    ocr_possible: str = ""  # why OCR damage cannot be excluded (the origin is then undecided), or ""
    correction: Callable[[str], tuple[str, int]] | None = None
    count: int = 0
    describe: str = ""

    def __post_init__(self):
        if bool(self.corrected_latex) == (self.correction is not None):
            raise ValueError(f"erratum of {self.form!r}: give the corrected form whole or as a correction, not both")
        if not self.explanation:
            raise ValueError(f"erratum of {self.form!r}: say why the printed form is wrong")

    @property
    def origin(self) -> str:
        return "the print or the OCR, undecided" if self.ocr_possible else "the print"

    def corrected(self, printed: str) -> str:
        """The corrected form from the printed form's LaTeX (after the fixes)."""
        if self.correction is None:
            return self.corrected_latex
        text, n = self.correction(printed)
        if n != self.count:
            raise FixError(f"erratum of {self.form!r}: its correction applies {n} times, the record asserts {self.count}")
        return text


def _check_verdict(record):
    if record.verdict not in VERDICTS:
        raise ValueError(f"({record.number}): verdict={record.verdict!r}: state the verdict its evidence gives, one "
                         f"of {VERDICTS}")


@dataclass(frozen=True)
class Printed:
    """One numbered equation as printed."""

    number: int
    verdict: str  # the verdict its evidence gives (VERDICTS), stated where the record is: tests hold the audit to it
    title: str
    blocks: tuple[str, ...]  # verbatim OCR text, each one whole line of the paper file
    lines: tuple[int, ...]  # the line of irie-ueda-1967.txt (1-based) each block is, one per block
    forms: tuple[tuple[str, str], ...]  # (form name, regex over the fixed text: one group, or one per side)
    fixes: tuple[OcrFix, ...] = ()
    errata: tuple[Erratum, ...] = ()
    note: str = ""
    notation: tuple[Notation, ...] = ()  # the paper's own spellings, read as the text defines them (not fixes)

    def __post_init__(self):
        _check_verdict(self)
        if len(self.lines) != len(self.blocks):
            raise ValueError(f"({self.number}): {len(self.blocks)} blocks but {len(self.lines)} line numbers")
        names = [x.name for x in self.notation + self.fixes]
        if len(set(names)) != len(names):
            raise ValueError(f"({self.number}): a name is given to two fixes or notations: {names}")

    @property
    def verbatim(self) -> str:
        return "\n".join(self.blocks)

    def fixed_text(self, skip: str | None = None, alternative: str | None = None) -> str:
        """The blocks read in the paper's notation and with every fix applied (or every notation and fix but
        ``skip``; with the fix named ``alternative`` replaced by its alternative reading)."""
        text = self.verbatim
        for reading in self.notation:
            if reading.name != skip:
                text = reading.apply(text)
        for fix in self.fixes:
            if fix.name == alternative:
                text = fix.as_alternative().apply(text)
            elif fix.name != skip:
                text = fix.apply(text)
        return text

    def marked_blocks(self) -> tuple[str, ...]:
        """The fixed text of each block with every literal fix marked ``⟦k: old → new⟧`` (k its
        1-based position in ``fixes``) and every reading of the paper's notation ``⟦notation k: old → new⟧``;
        a layout fix is not marked inline (it rewrites the display)."""
        text, spans = self.verbatim, {}
        for k, reading in enumerate(self.notation, 1):
            token = f"\ue000n{k}\ue001"
            head, old, new, tail = _changed_span(reading.old, reading.new)
            spans[token] = f"⟦notation {k}: {old} → {new}⟧"
            text = text.replace(reading.old, head + token + tail)
        for k, fix in enumerate(self.fixes, 1):
            if fix.transform is not None:
                text = fix.apply(text)
                continue
            token = f"\ue000{k}\ue001"
            head, old, new, tail = _changed_span(fix.old, fix.new)
            spans[token] = f"⟦{k}: {old} → {new}⟧"
            if text.count(fix.old) != fix.count:
                return tuple(self.fixed_text().split("\n"))  # fixes overlap: no marks
            text = text.replace(fix.old, head + token + tail)
        for token, mark in spans.items():
            text = text.replace(token, mark)
        return tuple(text.split("\n"))

    def corrected_forms(self, skip: str | None = None, alternative: str | None = None) -> dict[str, str]:
        """LaTeX of each erratum's corrected form (form name -> LaTeX), read as ``form_latex`` reads the printed
        forms (a correction rewrites the printed form so read; a whole corrected form takes a literal fix's
        alternative reading where the fix's replacement stands in it)."""
        printed = self.form_latex(skip, alternative) if any(e.correction for e in self.errata) else {}
        fix = next((f for f in self.fixes if f.name == alternative), None)
        out = {}
        for e in self.errata:
            if e.correction is not None:
                out[e.form] = e.corrected(printed[e.form])
            elif fix is not None and fix.alternative:
                out[e.form] = e.corrected_latex.replace(fix.new, fix.alternative)
            else:
                out[e.form] = e.corrected_latex
        return out

    def form_latex(self, skip: str | None = None, alternative: str | None = None) -> dict[str, str]:
        """LaTeX of each printed form, after the fixes."""
        text = self.fixed_text(skip, alternative)
        out = {}
        for name, pattern in self.forms:
            m = re.search(pattern, text, flags=re.S)
            if m is None:
                raise ValueError(f"({self.number}): form {name!r} not found by {pattern!r}")
            # a form of a chained equality a = b = c is pieced together from its parts: one group per side
            out[name] = " = ".join(g.strip() for g in m.groups())
        return out


# --- helpers shared by the records -------------------------------------------------

def _regroup(rows_per_column: int, columns: int, entry):
    """A transform that rewrites the first ``bmatrix`` holding ``rows_per_column * columns`` one-entry
    rows into a ``rows_per_column x columns`` matrix, entry (r, c) taken from ``entry(r, c)`` of the
    list; its count is the number of entries moved."""

    def transform(text: str) -> tuple[str, int]:
        m = re.search(r"\\begin\{bmatrix\}(.*?)\\end\{bmatrix\}", text, flags=re.S)
        if m is None:
            return text, 0
        entries = [e.strip() for e in m.group(1).split(r"\\")]
        if len(entries) != rows_per_column * columns or any("&" in e for e in entries):
            return text, 0
        rows = [" & ".join(entries[entry(r, c)] for c in range(columns)) for r in range(rows_per_column)]
        body = r"\begin{bmatrix} " + r" \\ ".join(rows) + r" \end{bmatrix}"
        return text[: m.start()] + body + text[m.end():], len(entries)

    return transform


def regroup_column(rows_per_column: int, columns: int):
    """Layout fix: a matrix printed as one column, listed column by column."""
    return _regroup(rows_per_column, columns, lambda r, c: c * rows_per_column + r)


def regroup_rows(rows_per_column: int, columns: int):
    """The other reading of a one-column matrix: its entries listed row by row (row-major)."""
    return _regroup(rows_per_column, columns, lambda r, c: r * columns + c)


@dataclass(frozen=True)
class Lost:
    """An equation lost from the OCR text, with part of the text around it.

    It holds what survives (``blocks``: verbatim lines of the paper, with their line numbers, as in
    ``Printed``), what the project's reconstruction assumes (``assumed``: one statement each) and the
    reconstructed forms (``forms``: form name -> LaTeX, in the canonical spellings): what the lost text
    must hold, the project's, not the paper's, since what was printed is undetermined.  The audit
    compares them with the derivation and gives the verdict ``lost``; a lost equation that cannot be
    rebuilt has no forms and says why (``why_not``): its verdict is ``undetermined``.  Listed in a
    module's ``LOST`` tuple.
    """

    number: int
    verdict: str  # "lost", or "undetermined" where it cannot be rebuilt: what the audit must give
    title: str
    blocks: tuple[str, ...]
    lines: tuple[int, ...]
    assumed: tuple[str, ...]
    forms: tuple[tuple[str, str], ...] = ()
    why_not: str = ""
    note: str = ""
    basis: str = ""  # what shows how much is lost (the table of contents, the surviving text against its neighbours')

    def __post_init__(self):
        if len(self.lines) != len(self.blocks):
            raise ValueError(f"({self.number}): {len(self.blocks)} blocks but {len(self.lines)} line numbers")
        _check_verdict(self)
        if bool(self.forms) == bool(self.why_not):
            raise ValueError(f"({self.number}): a lost equation has reconstructed forms or says why it has none")

    @property
    def verbatim(self) -> str:
        return "\n".join(self.blocks)

    def form_latex(self) -> dict[str, str]:
        return dict(self.forms)


def record_modules() -> tuple[str, ...]:
    """The modules of this package, in name order (the record files are found, not listed)."""
    return tuple(sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.ispkg))


def rewrite(*pairs: tuple[str, str]) -> Callable[[str], tuple[str, int]]:
    """A transform of literal rewrites (old, new), each applied to every occurrence, in order; its count is the
    number of occurrences of each (-1, which no fix asserts, where they differ).  For an alternative reading that
    places a repair elsewhere (a lost bracket closed at another place) or reads two places of the text together."""
    def transform(text: str) -> tuple[str, int]:
        counts = []
        for old, new in pairs:
            counts.append(text.count(old))
            text = text.replace(old, new)
        return text, (counts[0] if len(set(counts)) == 1 else -1)
    return transform


def _join_display(text: str, pages: str | None, lines) -> tuple[str, int]:
    """One expression from an aligned display split over lines and blocks: the page breaks ``pages`` become
    a line end, the line breaks ``lines`` (pattern, replacement; or a transform ``text -> (text, n)``) go, and the
    invisible delimiters ``\\left.``, ``\\right.``; the line ends are kept, so that the report shows the repaired
    text line by line."""
    n_pages = 0
    if pages:
        text, n_pages = re.subn(pages, " \n ", text)
    text, n_lines = lines(text) if callable(lines) else re.subn(lines[0], lines[1], text)
    text, dots = re.subn(r"\\(?:left|right)\.", "", text)
    return text, n_pages + n_lines + dots


def join_display(count: int, *, lines, pages: str | None = None) -> OcrFix:
    """The layout fix "join-display": a display that breaks one expression over lines (and, at a page break,
    blocks), each record's text breaking its lines and pages its own way, given as ``lines`` (a pattern and its
    replacement, or a transform) and ``pages`` (a pattern)."""
    return OcrFix(name="join-display", category="layout", count=count,
                  reason="The display breaks one expression over several lines (and blocks, at a page break), with "
                  "the alignment marks at each break and the invisible \\right. and \\left. LaTeX needs where a "
                  "break falls inside a group: a layout of the page, not mathematics.  Joined, each form is one "
                  "expression the parser reads.",
                  transform=functools.partial(_join_display, pages=pages, lines=lines),
                  describe="page breaks, line breaks \\\\ with their alignment marks, and the invisible \\left. "
                  "\\right. of the display removed",
                  alternative_reading="none: these are the display's breaks and the invisible delimiters LaTeX "
                  "needs at them; every line after the first begins with a sign or closes a group the line before "
                  "opened (it has no left side), so read as an equation of its own none is one",
                  transcription="layout")


def display_rows(rows) -> tuple[tuple[str, ...], tuple[int, ...]]:
    """(blocks, lines) of a display given as its (line, block) rows."""
    return tuple(b for _, b in rows), tuple(n for n, _ in rows)


def chi_for_lambda(count: int) -> OcrFix:
    """The glyph fix "chi-for-lambda": χ printed for the kingpin inclination λ (§4's (43)-(54))."""
    return OcrFix(name="chi-for-lambda", category="glyph", old=r"\chi", new=r"\lambda", count=count,
                  reason="The OCR prints χ for the kingpin inclination λ throughout §4 (the symbol table's note on "
                  "lam); the kingpin frame (6) is built from λ and θ_K alone.",
                  alternative_reading="none: χ names nothing in the paper (no quantity is defined as χ, and none is "
                  "a function of it); λ is the kingpin frame's inclination, the one angle of (6) beside θ_K, and the "
                  "last line of (54) prints λ itself where the others print χ",
                  transcription="spelling")


def all_records() -> tuple[Printed, ...]:
    """Every record of every module of derive.paper with a RECORDS tuple, by equation number;
    an equation number claimed twice is refused, naming both places."""
    where: dict[int, str] = {}
    records = []
    for name in record_modules():
        module = importlib.import_module(f"{__name__}.{name}")
        listed = getattr(module, "RECORDS", ())
        left_out = sorted(v.number for v in vars(module).values() if isinstance(v, Printed) and v not in listed)
        if left_out:
            raise ValueError(f"derive/paper/{name}.py defines records of {left_out} that its RECORDS does not list")
        for r in listed:
            if r.number in where:
                raise ValueError(f"duplicate equation number ({r.number}) in derive/paper: "
                                 f"{where[r.number]} and {name}")
            where[r.number] = name
            records.append(r)
    return tuple(sorted(records, key=lambda r: r.number))


def all_lost() -> tuple[Lost, ...]:
    """Every lost equation of every module of derive.paper with a LOST tuple, by equation number; a
    number that is also a printed record, or lost twice, is refused."""
    printed = {r.number for r in all_records()}
    where: dict[int, str] = {}
    out = []
    for name in record_modules():
        for r in getattr(importlib.import_module(f"{__name__}.{name}"), "LOST", ()):
            if r.number in where or r.number in printed:
                raise ValueError(f"equation ({r.number}) is lost in derive/paper/{name}.py and recorded elsewhere too")
            where[r.number] = name
            out.append(r)
    return tuple(sorted(out, key=lambda r: r.number))
