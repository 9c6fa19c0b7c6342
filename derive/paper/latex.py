"""Strict LaTeX -> SymPy conversion for the restricted LaTeX of Irie & Ueda (1967).

Only what the OCR'd paper uses is accepted; anything else is a :class:`LatexError`
that quotes the offending position.  Nothing is guessed: an identifier that is not
one of the caller's ``names`` is an error, never a fresh symbol.

Public API::

    parse(src, names) -> sympy.Expr | sympy.Matrix | sympy.Equality
    LatexError(ValueError)

Summary of the accepted language
--------------------------------
* numbers ``2``, ``0.25`` (decimals become exact ``Rational``), ``+ -`` (binary and
  unary), juxtaposition, ``\\cdot`` and ``\\times`` = multiplication, ``/`` (divides
  by the next single factor, left to right, same precedence as multiplication),
  ``\\frac{a}{b}``, ``x^2`` / ``x^{...}``, ``\\sqrt{...}``;
* groups ``( ) [ ] \\{ \\} { }``, optionally ``\\left``/``\\right`` (``\\left.``,
  ``\\right.`` invisible) and ``\\big \\Big \\bigg \\Bigg`` (+ ``l``/``r``) prefixes;
  the delimiter *shapes* must match;
* ``\\sin \\cos \\tan \\sec \\csc \\cot`` with optional power (``\\sin^2 x`` =
  ``sin(x)**2``) or inverse (``\\sin^{-1}`` = ``asin``), ``\\arcsin \\arccos
  \\arctan``; an undelimited argument is the next single factor;
* ``\\begin{bmatrix}``/``\\begin{pmatrix}`` ... ``\\end{...}`` with ``&`` and ``\\\\``;
* one top-level ``=`` gives ``Eq(lhs, rhs, evaluate=False)`` (scalar sides only);
* ignored: ``\\quad \\qquad \\, \\; \\: \\! \\  ~``, ``&`` outside matrices,
  trailing ``,``/``.``.
* refused (the caller normalises first): ``\\text``, ``\\tag``, a final
  ``\\quad (n)`` equation number, ``$``, ``\\\\`` outside matrices, environments
  other than bmatrix/pmatrix, ``,`` inside the expression, chained ``=``, a
  relation with a matrix side, ``\\right. \\left.`` line-split pairs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import sympy
from sympy.matrices import MatrixBase

__all__ = ["LatexError", "parse"]


class LatexError(ValueError):
    """Conversion failure.  ``str(err)`` shows the reason, the offset and a caret
    under the offending spot of the source (or the remaining text)."""

    def __init__(self, reason: str, src: str | None = None, pos: int | None = None):
        self.reason = reason
        self.src = src
        self.pos = pos
        super().__init__(self._format())

    def _format(self) -> str:
        if self.src is None or self.pos is None:
            return self.reason
        src, pos = self.src, max(0, min(self.pos, len(self.src)))
        lo, hi = max(0, pos - 50), min(len(src), pos + 30)
        prefix = ("..." if lo > 0 else "") + src[lo:pos]
        suffix = src[pos:hi] + ("..." if hi < len(src) else "")
        line = (prefix + suffix).replace("\n", " ").replace("\t", " ")
        where = "at end of input" if pos >= len(src) else f"at offset {pos}"
        return f"{self.reason}\n{where}:\n  {line}\n  {' ' * len(prefix)}^"


# --------------------------------------------------------------------------- lexer


@dataclass(frozen=True)
class _Tok:
    text: str
    pos: int  # start offset in the source
    end: int  # end offset in the source


_SPACING = {r"\quad", r"\qquad", r"\,", r"\;", r"\:", r"\!", r"\>", "\\ ", "~"}
_DECORATIONS = {
    r"\dot", r"\ddot", r"\vec", r"\hat", r"\bar", r"\tilde", r"\overline",
    r"\mathcal", r"\mathrm", r"\mathbf", r"\boldsymbol", r"\mathit",
}
_SIZES = {
    r"\big", r"\Big", r"\bigg", r"\Bigg",
    r"\bigl", r"\Bigl", r"\biggl", r"\Biggl",
    r"\bigr", r"\Bigr", r"\biggr", r"\Biggr",
}
# delimiter spelling -> shape
_OPEN = {"(": "(", "[": "[", r"\{": "{", r"\lbrace": "{", r"\lbrack": "["}
_CLOSE = {")": "(", "]": "[", r"\}": "{", r"\rbrace": "{", r"\rbrack": "["}
_SHAPE_TEXT = {"(": ("(", ")"), "[": ("[", "]"), "{": (r"\{", r"\}"), "tex": ("{", "}")}
_FUNCS = {
    r"\sin": sympy.sin, r"\cos": sympy.cos, r"\tan": sympy.tan,
    r"\sec": sympy.sec, r"\csc": sympy.csc, r"\cot": sympy.cot,
}
_INVERSE = {
    r"\sin": sympy.asin, r"\cos": sympy.acos, r"\tan": sympy.atan,
    r"\sec": sympy.asec, r"\csc": sympy.acsc, r"\cot": sympy.acot,
}
_ARCFUNCS = {r"\arcsin": sympy.asin, r"\arccos": sympy.acos, r"\arctan": sympy.atan}
_MATRIX_ENVS = {"bmatrix", "pmatrix"}
_GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta",
    "theta", "vartheta", "iota", "kappa", "lambda", "mu", "nu", "xi", "pi",
    "varpi", "rho", "varrho", "sigma", "varsigma", "tau", "upsilon", "phi",
    "varphi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi",
    "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega", "ell",
}


def _tokenize(src: str) -> list[_Tok]:
    toks: list[_Tok] = []
    i, n = 0, len(src)
    while i < n:
        c = src[i]
        if c.isspace():
            i += 1
            continue
        if c == "\\":
            if i + 1 >= n:
                raise LatexError("lone backslash at end of input", src, i)
            j = i + 1
            if src[j].isalpha() and src[j].isascii():
                while j < n and src[j].isalpha() and src[j].isascii():
                    j += 1
                text = src[i:j]
                if text in (r"\begin", r"\end"):
                    k = j
                    while k < n and src[k].isspace():
                        k += 1
                    if k >= n or src[k] != "{":
                        raise LatexError(f"expected '{{environment}}' after {text}", src, k)
                    close = src.find("}", k)
                    if close < 0:
                        raise LatexError(f"unterminated environment name after {text}", src, k)
                    env = src[k + 1:close].strip()
                    text = f"{text}{{{env}}}"
                    j = close + 1
                toks.append(_Tok(text, i, j))
                i = j
            else:
                toks.append(_Tok(src[i:i + 2], i, i + 2))
                i += 2
            continue
        toks.append(_Tok(c, i, i + 1))
        i += 1
    return toks


def _is_atom(t: _Tok) -> bool:
    """A token that may stand alone as a one-token sub/superscript argument."""
    return t.text not in ("{", "}", "_", "^", "&", r"\\") and not t.text.startswith(
        (r"\begin{", r"\end{")
    )


def _normalize(toks: list[_Tok]) -> list[_Tok]:
    """Drop spacing; ``_{X}``->``_X``, ``^{X}``->``^X``, ``\\dot{X}``->``\\dot X`` for a
    single token X; ``\\ast``->``*``; ``^\\prime``->``'``."""
    out = [t if t.text != r"\ast" else _Tok("*", t.pos, t.end) for t in toks if t.text not in _SPACING]
    res: list[_Tok] = []
    k = 0
    while k < len(out):
        t = out[k]
        res.append(t)
        if (
            (t.text in ("_", "^") or t.text in _DECORATIONS)
            and k + 3 < len(out)
            and out[k + 1].text == "{"
            and out[k + 3].text == "}"
            and _is_atom(out[k + 2])
        ):
            res.append(out[k + 2])
            k += 4
            continue
        k += 1
    final: list[_Tok] = []
    for t in res:
        if t.text == r"\prime" and final and final[-1].text == "^":
            up = final.pop()
            final.append(_Tok("'", up.pos, t.end))
        else:
            final.append(t)
    return final


# --------------------------------------------------------------------------- names


class _Names:
    """Trie over normalized token spellings; longest match wins."""

    def __init__(self, names: Mapping[str, object]):
        self.root: dict = {}
        self.spellings: dict[tuple[str, ...], str] = {}
        for spelling, value in names.items():
            if not isinstance(spelling, str):
                raise TypeError(f"names keys must be str, got {spelling!r}")
            toks = _normalize(_tokenize(spelling))
            if not toks:
                raise LatexError(f"empty name spelling '{spelling}' in names")
            if not isinstance(value, (sympy.Basic, MatrixBase)):
                value = sympy.sympify(value, strict=True)
            key = tuple(t.text for t in toks)
            if key in self.spellings:
                other = self.spellings[key]
                if names[other] != value:
                    raise LatexError(
                        f"names '{other}' and '{spelling}' are the same spelling "
                        "but map to different objects"
                    )
                continue
            self.spellings[key] = spelling
            node = self.root
            for text in key:
                node = node.setdefault(text, {})
            node[None] = (spelling, value)

    def match(self, toks: list[_Tok], i: int):
        """Longest name starting at token i -> (n_tokens, spelling, value) or None."""
        node, best, k = self.root, None, i
        while k < len(toks) and toks[k].text in node:
            node = node[toks[k].text]
            k += 1
            if None in node:
                best = (k - i, *node[None])
        return best

    def starting_with(self, text: str) -> list[str]:
        node = self.root.get(text)
        found: list[str] = []

        def walk(nd):
            for key, sub in nd.items():
                if key is None:
                    found.append(sub[0])
                else:
                    walk(sub)

        if node is not None:
            walk(node)
        return sorted(found)


# --------------------------------------------------------------------------- parser


def _is_matrix(v) -> bool:
    return isinstance(v, MatrixBase) or bool(getattr(v, "is_Matrix", False))


def _is_digit(t: _Tok | None) -> bool:
    return t is not None and len(t.text) == 1 and t.text in "0123456789"


class _Parser:
    def __init__(self, src: str, toks: list[_Tok], names: _Names):
        self.src = src
        self.toks = toks
        self.names = names
        self.i = 0

    # -- helpers -------------------------------------------------------------
    def peek(self, k: int = 0) -> _Tok | None:
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else None

    def text(self, k: int = 0) -> str | None:
        t = self.peek(k)
        return None if t is None else t.text

    def pos(self, k: int = 0) -> int:
        t = self.peek(k)
        return len(self.src) if t is None else t.pos

    def next(self) -> _Tok:
        t = self.toks[self.i]
        self.i += 1
        return t

    def found(self, k: int = 0) -> str:
        t = self.peek(k)
        return "end of input" if t is None else f"'{t.text}'"

    def error(self, reason: str, pos: int | None = None) -> LatexError:
        return LatexError(reason, self.src, self.pos() if pos is None else pos)

    def arith(self, op, a, b, pos: int, what: str):
        try:
            return op(a, b)
        except LatexError:
            raise
        except Exception as exc:  # ShapeError, TypeError, NonSquareMatrixError ...
            raise self.error(f"cannot {what}: {type(exc).__name__}: {exc}", pos) from None

    # -- grammar -------------------------------------------------------------
    def parse_top(self):
        lhs = self.parse_expr()
        if self.text() != "=":
            self.expect_end()
            return lhs
        eq_pos = self.pos()
        self.next()
        rhs = self.parse_expr()
        if self.text() == "=":
            raise self.error(
                "chained relation 'a = b = c' is not supported; pass one '=' at a time"
            )
        self.expect_end()
        if _is_matrix(lhs) or _is_matrix(rhs):
            raise self.error(
                "relation with a matrix side cannot become sympy.Eq; "
                "split the relation and parse each side separately",
                eq_pos,
            )
        return sympy.Eq(lhs, rhs, evaluate=False)

    def expect_end(self):
        t = self.peek()
        if t is None:
            return
        if t.text in _CLOSE or t.text in ("}", r"\right") or t.text in _SIZES:
            raise self.error(f"unbalanced delimiter: '{t.text}' closes nothing")
        if t.text == r"\\":
            raise self.error(
                r"line break '\\' outside a matrix: join the lines of a multi-line "
                "equation before parsing"
            )
        if t.text == ",":
            raise self.error(
                "',' inside the expression: several equations on one line must be "
                "split by the caller (only a trailing ',' is ignored)"
            )
        raise self.error(f"unexpected '{t.text}': expected an operator or end of input")

    def parse_expr(self):
        """expr := ['+'|'-'] term (('+'|'-') term)*"""
        sign_pos = self.pos()
        sign = self.text()
        if sign in ("+", "-"):
            self.next()
        value = self.parse_term()
        if sign == "-":
            value = self.arith(lambda a, _b: -a, value, None, sign_pos, "negate")
        while self.text() in ("+", "-"):
            op_pos = self.pos()
            op = self.next().text
            rhs = self.parse_term()
            if op == "+":
                value = self.arith(lambda a, b: a + b, value, rhs, op_pos, "add")
            else:
                value = self.arith(lambda a, b: a - b, value, rhs, op_pos, "subtract")
        return value

    def starts_factor(self) -> bool:
        t = self.text()
        if t is None:
            return False
        if t in ("+", "-", "=", ",", ".", "&", r"\\", "}", r"\right", r"\cdot", r"\times", "/"):
            return False
        if t in _CLOSE or t.startswith(r"\end{"):
            return False
        if t in _SIZES:
            return self.text(1) not in _CLOSE
        return True

    def parse_term(self):
        """term := factor ((\\cdot | \\times | '/' | <juxtaposition>) factor)*"""
        value = self.parse_factor()
        while True:
            t = self.text()
            if t in (r"\cdot", r"\times"):
                op_pos = self.pos()
                self.next()
                if not self.starts_factor():
                    raise self.error(f"expected a factor after {t}, found {self.found()}")
                rhs = self.parse_factor()
                if t == r"\times" and _is_matrix(value) and _is_matrix(rhs):
                    raise self.error(
                        r"'\times' between two matrices (cross product?) is not "
                        "supported; write the product explicitly",
                        op_pos,
                    )
                value = self.arith(lambda a, b: a * b, value, rhs, op_pos, "multiply")
            elif t == "/":
                op_pos = self.pos()
                self.next()
                if not self.starts_factor():
                    raise self.error(f"expected a factor after '/', found {self.found()}")
                rhs = self.parse_factor()
                value = self.arith(lambda a, b: a / b, value, rhs, op_pos, "divide")
            elif self.starts_factor():
                op_pos = self.pos()
                rhs = self.parse_factor()
                value = self.arith(lambda a, b: a * b, value, rhs, op_pos, "multiply")
            else:
                return value

    def parse_factor(self):
        """factor := primary ['^' script]"""
        base = self.parse_primary()
        if self.text() == "^":
            op_pos = self.pos()
            self.next()
            exp = self.parse_script("exponent")
            if _is_matrix(exp):
                raise self.error("matrix exponent", op_pos)
            base = self.arith(lambda a, b: a**b, base, exp, op_pos, "raise to a power")
            if self.text() == "^":
                raise self.error("double superscript: use braces, e.g. {x^{a}}^{b}")
        if self.text() == "_":
            raise self.error("subscript on something that is not a name")
        return base

    def parse_script(self, what: str):
        """Argument of ^ (or \\frac, \\sqrt): a braced expression or one token."""
        t = self.peek()
        if t is None:
            raise self.error(f"expected {what}, found end of input")
        if t.text == "{":
            return self.parse_group()
        if _is_digit(t):
            self.next()
            return sympy.Integer(int(t.text))
        m = self.names.match(self.toks, self.i)
        if m is not None and m[0] == 1:
            self.next()
            return m[2]
        if m is None and (t.text.isalpha() or t.text[1:] in _GREEK):
            raise self.unknown_symbol(self.i)
        raise self.error(
            f"expected {what}: a braced group, a single digit or a one-token name, "
            f"found {self.found()}"
        )

    def parse_primary(self):
        t = self.peek()
        if t is None:
            raise self.error("expected an operand, found end of input")
        text = t.text
        m = self.names.match(self.toks, self.i)
        if m is not None:
            return self.take_name(m)
        if _is_digit(t):
            return self.parse_number()
        if text in _OPEN or text in (r"\left", "{") or text in _SIZES:
            return self.parse_group()
        if text in (r"\frac", r"\dfrac", r"\tfrac"):
            self.next()
            num = self.parse_script(rf"numerator of {text}")
            den_pos = self.pos()
            den = self.parse_script(rf"denominator of {text}")
            return self.arith(lambda a, b: a / b, num, den, den_pos, "divide")
        if text == r"\sqrt":
            self.next()
            if self.text() == "[":
                raise self.error(r"\sqrt[n]{...} is not supported")
            arg_pos = self.pos()
            arg = self.parse_script(r"argument of \sqrt")
            if _is_matrix(arg):
                raise self.error(r"\sqrt of a matrix", arg_pos)
            return sympy.sqrt(arg)
        if text in _FUNCS or text in _ARCFUNCS:
            return self.parse_function()
        if text.startswith(r"\begin{"):
            return self.parse_matrix()
        if text in (r"\text", r"\textrm", r"\mbox"):
            raise self.error(f"{text}{{...}} must be removed by the caller before parsing")
        if text == r"\tag":
            raise self.error(r"equation tag \tag{...} must be removed by the caller")
        if text == "$":
            raise self.error("math delimiters '$' must be removed by the caller")
        if text.isalpha() or text in _DECORATIONS or text[1:] in _GREEK:
            raise self.unknown_symbol(self.i)
        if text in ("_", "^", "'"):
            raise self.error(f"unexpected '{text}': it must follow a name")
        if text.startswith("\\"):
            raise self.error(f"unsupported command '{text}': expected an operand")
        raise self.error(f"expected an operand, found '{text}'")

    def take_name(self, m):
        n, spelling, value = m
        start = self.i
        self.i += n
        nxt = self.text()
        if nxt in ("_", "'") or (nxt == "^" and self.text(1) in ("*", "'")):
            raise self.unknown_symbol(start, hint=f"(the prefix '{spelling}' is a name)")
        return value

    def unknown_symbol(self, j: int, hint: str = "") -> LatexError:
        toks = self.toks
        k = j + 1
        if toks[j].text in _DECORATIONS and k < len(toks):
            k = self._skip_arg(k)
        while k < len(toks):
            t = toks[k].text
            if t == "'":
                k += 1
            elif t == "_" and k + 1 < len(toks):
                k = self._skip_arg(k + 1)
            elif t == "^" and k + 1 < len(toks) and toks[k + 1].text in ("*", "'"):
                k += 2
            else:
                break
        spelling = self.src[toks[j].pos:toks[k - 1].end]
        similar = [s for s in self.names.starting_with(toks[j].text)][:8]
        msg = f"unknown symbol '{spelling}': no entry of names matches"
        from derive.symbols import SYMBOLS

        owners = [s.name for s in SYMBOLS if spelling in s.ocr_spellings]
        if owners:
            msg += f" (it is a recorded OCR spelling of {', '.join(owners)}: repair it with a named OcrFix, or read it as the paper's notation where the text defines it)"
        if hint:
            msg += " " + hint
        if similar:
            msg += "; names starting the same way: " + ", ".join(similar)
        return LatexError(msg, self.src, toks[j].pos)

    def _skip_arg(self, k: int) -> int:
        """Index after one TeX argument (single token or balanced {...}) at k."""
        toks = self.toks
        if toks[k].text != "{":
            return k + 1
        depth = 0
        while k < len(toks):
            if toks[k].text == "{":
                depth += 1
            elif toks[k].text == "}":
                depth -= 1
                if depth == 0:
                    return k + 1
            k += 1
        return k

    def parse_number(self):
        digits = ""
        while _is_digit(self.peek()):
            digits += self.next().text
        if self.text() == "." and _is_digit(self.peek(1)):
            self.next()
            digits += "."
            while _is_digit(self.peek()):
                digits += self.next().text
        return sympy.Rational(digits) if "." in digits else sympy.Integer(int(digits))

    def read_delim(self, side: str):
        """Read an (optionally \\left/\\right or size-prefixed) delimiter.
        Returns (shape, via_left_right, token)."""
        t = self.peek()
        table = _OPEN if side == "open" else _CLOSE
        if t is not None and (t.text in (r"\left", r"\right") or t.text in _SIZES):
            prefix = self.next()
            if (side, prefix.text) in (("open", r"\right"), ("close", r"\left")):
                raise self.error(f"unexpected {prefix.text}", prefix.pos)
            d = self.peek()
            if d is None:
                raise self.error(f"expected a delimiter after {prefix.text}, found end of input")
            if d.text == "." and prefix.text in (r"\left", r"\right"):
                self.next()
                return ".", True, prefix
            if d.text not in table:
                raise self.error(
                    f"expected {'an opening' if side == 'open' else 'a closing'} delimiter "
                    f"after {prefix.text}, found '{d.text}'"
                )
            self.next()
            return table[d.text], prefix.text in (r"\left", r"\right"), prefix
        if t is not None and t.text in table:
            self.next()
            return table[t.text], False, t
        if side == "open" and t is not None and t.text == "{":
            self.next()
            return "tex", False, t
        if side == "close" and t is not None and t.text == "}":
            self.next()
            return "tex", False, t
        raise self.error(f"expected a delimiter, found {self.found()}")

    def parse_group(self):
        open_pos = self.pos()
        shape, via_lr, _ = self.read_delim("open")
        opener = self.src[open_pos:self.toks[self.i - 1].end]
        if self.text() in _CLOSE or self.text() in ("}", r"\right"):
            raise self.error("empty group")
        value = self.parse_expr()
        close_pos = self.pos()
        want = "'\\right...'" if shape == "." else f"'{_SHAPE_TEXT[shape][1]}'"
        t = self.text()
        if t is None or not (t in _CLOSE or t in ("}", r"\right") or (t in _SIZES and self.text(1) in _CLOSE)):
            raise self.error(
                f"expected {want} to close the delimiter opened at offset {open_pos}, "
                f"found {self.found()}"
            )
        cshape, cvia_lr, _ = self.read_delim("close")
        if shape == "." and not cvia_lr:
            raise self.error(r"'\left.' must be closed by '\right<delimiter>'", close_pos)
        if cshape == "." and not via_lr:
            raise self.error(
                r"'\right.' closes a delimiter not opened by '\left' "
                f"(opened at offset {open_pos})",
                close_pos,
            )
        if shape != "." and cshape != "." and shape != cshape:
            raise self.error(
                f"mismatched delimiters: '{opener}' at offset {open_pos} "
                f"closed by '{self.src[close_pos:self.toks[self.i - 1].end]}'; expected {want}",
                close_pos,
            )
        return value

    def parse_function(self):
        ftok = self.next()
        name = ftok.text
        exp = None
        if self.text() == "^":
            exp_pos = self.pos()
            self.next()
            exp = self.parse_script(f"exponent of {name}")
            if _is_matrix(exp):
                raise self.error("matrix exponent", exp_pos)
            if name in _ARCFUNCS and exp == -1:
                raise self.error(f"{name}^{{-1}} is ambiguous", exp_pos)
        arg_pos = self.pos()
        arg = self.parse_func_arg(name)
        if self.text() == "^":
            raise self.error(
                f"ambiguous power after the argument of {name}: write {name}^{{n}} x "
                f"or {name}{{(x^{{n}})}}"
            )
        if _is_matrix(arg):
            raise self.error(f"{name} of a matrix", arg_pos)
        if name in _ARCFUNCS:
            value = _ARCFUNCS[name](arg)
        elif exp is not None and exp == -1:
            return _INVERSE[name](arg)
        else:
            value = _FUNCS[name](arg)
        if exp is not None:
            value = value**exp
        return value

    def parse_func_arg(self, fname: str):
        t = self.peek()
        if t is None:
            raise self.error(f"expected the argument of {fname}, found end of input")
        m = self.names.match(self.toks, self.i)
        if m is not None:
            return self.take_name(m)
        if _is_digit(t):
            return self.parse_number()
        if t.text in _OPEN or t.text in (r"\left", "{") or t.text in _SIZES:
            return self.parse_group()
        if t.text in (r"\frac", r"\dfrac", r"\tfrac", r"\sqrt") or t.text in _FUNCS or t.text in _ARCFUNCS:
            return self.parse_primary()
        if t.text.isalpha() or t.text in _DECORATIONS or t.text[1:] in _GREEK:
            raise self.unknown_symbol(self.i)
        raise self.error(
            f"expected the argument of {fname} (a name, number, group, \\frac, \\sqrt "
            f"or function), found {self.found()}"
        )

    def parse_matrix(self):
        btok = self.next()
        env = btok.text[len(r"\begin{"):-1]
        if env not in _MATRIX_ENVS:
            raise self.error(
                f"unsupported environment '{env}' (only bmatrix, pmatrix); "
                "the caller must unwrap aligned/cases/... first",
                btok.pos,
            )
        end_text = rf"\end{{{env}}}"
        rows: list[list] = [[]]
        row_pos = [self.pos()]
        while True:
            if self.text() == end_text and not rows[-1]:
                if len(rows) > 1:  # trailing \\ before \end
                    rows.pop()
                    row_pos.pop()
                    break
                raise self.error("empty matrix")
            cell_pos = self.pos()
            cell = self.parse_expr()
            if _is_matrix(cell):
                raise self.error("nested matrix inside a matrix cell", cell_pos)
            rows[-1].append(cell)
            t = self.text()
            if t == "&":
                self.next()
            elif t == r"\\":
                self.next()
                rows.append([])
                row_pos.append(self.pos())
            elif t == end_text:
                break
            elif t is not None and t.startswith(r"\end{"):
                raise self.error(f"expected '{end_text}' to close '{btok.text}' at offset {btok.pos}, found '{t}'")
            else:
                raise self.error(f"expected '&', '\\\\' or '{end_text}' in matrix, found {self.found()}")
        self.next()  # \end{env}
        width = len(rows[0])
        for r, p in zip(rows, row_pos):
            if len(r) != width:
                raise self.error(
                    f"ragged matrix: row has {len(r)} entries, the first row has {width}", p
                )
        return sympy.Matrix(rows)


# --------------------------------------------------------------------------- entry


def _strip_frame(src: str, toks: list[_Tok]) -> list[_Tok]:
    # equation number "\quad (12)" at the end would silently become a factor 12
    k = len(toks)
    while k and toks[k - 1].text in (",", "."):
        k -= 1
    if k >= 3 and toks[k - 1].text == ")":
        j = k - 2
        while j >= 0 and _is_digit(toks[j]):
            j -= 1
        if j < k - 2 and j >= 1 and toks[j].text == "(" and toks[j - 1].text in (r"\quad", r"\qquad"):
            raise LatexError(
                "equation number at the end: strip '\\quad (n)' before parsing", src, toks[j].pos
            )
    toks = _normalize(toks)
    while toks and toks[-1].text in (",", ".") and not (
        len(toks) >= 2 and (toks[-2].text in (r"\left", r"\right") or toks[-2].text in _SIZES)
    ):
        toks.pop()
    # '&' outside matrix environments is an alignment mark: drop it
    out: list[_Tok] = []
    depth = 0
    for t in toks:
        if t.text.startswith(r"\begin{"):
            depth += 1
        elif t.text.startswith(r"\end{"):
            depth -= 1
        if t.text == "&" and depth <= 0:
            continue
        out.append(t)
    # "\right. \\ & \left." is how the OCR splits one group over two lines; read
    # literally it would be a product of two groups, so refuse it.
    for k in range(len(out) - 3):
        if [t.text for t in out[k:k + 4]] == [r"\right", ".", r"\left", "."]:
            raise LatexError(
                r"'\right. \left.' pair (a group split over two lines): delete both "
                "to rejoin the group before parsing",
                src,
                out[k].pos,
            )
    return out


def parse(src: str, names: Mapping[str, sympy.Expr]) -> sympy.Expr | MatrixBase | sympy.Equality:
    """Convert one printed expression (or relation ``lhs = rhs``) to SymPy.

    ``names`` maps LaTeX spellings to SymPy objects.  Matching ignores whitespace,
    ``_L`` vs ``_{L}`` / ``^*`` vs ``^{*}`` (one-token scripts) and the longest
    spelling wins at every position.  Returns an Expr, a Matrix, or
    ``Eq(lhs, rhs, evaluate=False)``; raises :class:`LatexError` otherwise.
    """
    if not isinstance(src, str):
        raise TypeError("src must be str")
    table = _Names(names)
    toks = _strip_frame(src, _tokenize(src))
    if not toks:
        raise LatexError("empty expression", src, 0)
    return _Parser(src, toks, table).parse_top()
