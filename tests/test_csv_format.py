"""The CSV formatter (frontwheel._csvfmt, frontwheel._csv): the digits of '%.10g' over 10^7 doubles, csv.writer's
text cells, the pure-Python fallback, threads, the GIL, and real sweeps byte for byte against the CLI's writer."""
import csv
import io
import math
import os
import threading
import time
from fractions import Fraction

import numpy as np
import pytest

from frontwheel import _csv, _csvfmt, cli

CHUNK = 10**6


def python_digits(values) -> str:
    """The reference: '%.10g' % (v + 0.0) a line, '' where v is not finite, as one column of CSV text."""
    with np.errstate(invalid="ignore"):  # (a signalling NaN among random bit patterns)
        cells = list(map("%.10g".__mod__, (values + 0.0).tolist()))
    for k in np.flatnonzero(~np.isfinite(values)).tolist():
        cells[k] = ""
    return "\r\n".join(cells) + "\r\n" if cells else ""


def mismatches(values, got, want, count=5):
    g, w = got.split("\r\n"), want.split("\r\n")
    bad = [k for k in range(len(values)) if g[k] != w[k]][:count]
    return [(float(values[k]).hex(), repr(float(values[k])), g[k], w[k]) for k in bad]


def assert_digits(values, shortcut=True):
    """values formatted by frontwheel._csv, compared with Python's formatting byte for byte, CHUNK at a time."""
    for start in range(0, values.size, CHUNK):
        part = np.ascontiguousarray(values[start:start + CHUNK])
        got, want = _csv.format_rows("g", [part], shortcut=shortcut), python_digits(part)
        assert got == want, mismatches(part, got, want)


def random_bits(rng, n):
    """Uniformly random bit patterns: every exponent alike, NaNs, infinities and subnormals among them."""
    return rng.integers(0, 2**64, n, dtype=np.uint64, endpoint=False).view(np.float64)


def log_uniform(rng, n, lo=1e-25, hi=1e25):
    """Magnitudes uniform in log between lo and hi (the shortcut's range and beyond both its ends), either sign."""
    return np.exp(rng.uniform(np.log(lo), np.log(hi), n)) * rng.choice([-1.0, 1.0], n)


def near_powers_of_ten(steps=40):
    """10^j as the nearest double, for every j a double reaches, and its neighbours within ``steps`` ulps."""
    centres = np.array([float(f"1e{j}") for j in range(-323, 309)])
    centres = centres[centres > 0]
    out = [centres]
    up, down = centres.copy(), centres.copy()
    for _ in range(steps):
        up, down = np.nextafter(up, np.inf), np.nextafter(down, 0.0)
        out += [up, down]
    v = np.concatenate(out)
    return np.concatenate([v, -v])


def near_rounding_boundaries(rng, n, steps=3):
    """The doubles nearest to the half-way points between two ten-digit decimals, (D + 1/2) 10^(X-9), and their
    neighbours within ``steps`` ulps: D random (and 9999999999, where the digits carry to the next power), X from
    -30 to 30 and, sparser, across the whole range."""
    X = np.concatenate([rng.integers(-30, 31, n - n // 10), rng.integers(-310, 300, n // 10)])
    D = rng.integers(10**9, 10**10, n)
    D[: n // 20] = 10**10 - 1
    centres = np.array([float(f"{2 * int(d) + 1}e{int(x) - 10}") for d, x in zip(D, X)])
    centres = centres[np.isfinite(centres) & (centres > 0)]
    out, up, down = [centres], centres.copy(), centres.copy()
    for _ in range(steps):
        up, down = np.nextafter(up, np.inf), np.nextafter(down, 0.0)
        out += [up, down]
    return np.concatenate(out)


def exact_ties(rng, per_k=4000):
    """Doubles exactly half-way between two ten-digit decimals (rounded to even by '%.10g'): for 10^k v = D + 1/2,
    v = r / 2^(k+1) with r = (2D + 1) / 5^k odd (k >= 1), or v = (2D + 1) 10^j / 2 (k = -j <= 0)."""
    out = []
    for k in range(1, 14):
        lo, hi = -(-2 * 10**9 // 5**k), 2 * 10**10 // 5**k
        r = rng.integers(lo // 2, hi // 2, per_k) * 2 + 1
        r = r[(r >= lo) & (r < hi)]
        out.append(r.astype(np.float64) / 2.0 ** (k + 1))
    for j in range(0, 8):
        d = rng.integers(10**9, 10**10, per_k)
        out.append(np.array([float((2 * int(x) + 1) * 10**j) / 2 for x in d]))
    v = np.concatenate(out)
    return np.concatenate([v, -v])


def is_tie(v) -> bool:
    f = Fraction(float(v))
    k = 9 - math.floor(math.log10(abs(f)))
    s = abs(f) * Fraction(10) ** k
    if s >= 10**10:
        s /= 10
    return s - math.floor(s) == Fraction(1, 2)


def sweep_like(rng, n):
    """What the sweeps write: lengths in m times 1e3, angles in rad times 180/pi, forces, rates, small residues."""
    return np.concatenate([
        rng.uniform(-0.2, 0.2, n) * 1e3,
        rng.uniform(-0.5, 0.5, n) * (180 / math.pi),
        rng.uniform(-2e4, 2e4, n),
        rng.standard_normal(n) * 1e-13 * (180 / math.pi),
        np.round(rng.uniform(-100, 100, n), 3),  # grid inputs: A + k STEP
        np.arange(n) * 0.1 - 50.0,
    ])


def special_values(rng):
    sub = rng.integers(1, 2**52, 200_000, dtype=np.uint64).view(np.float64)  # subnormals
    tiny = np.array([5e-324, 2.2250738585072014e-308, np.nextafter(2.2250738585072014e-308, 0),
                     np.nextafter(2.2250738585072014e-308, 1), 1.7976931348623157e308, 2.0**64,
                     np.nextafter(2.0**64, 0), np.nextafter(2.0**64, np.inf), 1e-18, np.nextafter(1e-18, 0),
                     0.0, -0.0, np.nan, -np.nan, np.inf, -np.inf])
    ints = np.concatenate([np.arange(-100_000, 100_001), rng.integers(-2**53, 2**53, 500_000),
                           rng.integers(-2**63, 2**63 - 1, 200_000, dtype=np.int64)]).astype(np.float64)
    v = np.concatenate([sub, tiny, ints])
    return np.concatenate([v, -v])


def test_the_digits_are_pythons_over_ten_million_doubles():
    """'%.10g' % (v + 0.0), byte for byte, on >= 10^7 doubles: random bit patterns over the whole range, values
    near every power of ten and near the half-way points between ten-digit decimals, exact ties, subnormals, signed
    zeros, NaN and inf, integers, and values like the sweeps'.  Most of them take the exact shortcut (counted: the
    shortcut is what this checks), the rest snprintf."""
    rng = np.random.default_rng(20240611)
    ties = exact_ties(rng)
    assert all(is_tie(v) for v in ties[:: max(1, ties.size // 3000)]), "the tie generator must give ties"
    groups = {
        "random bit patterns": random_bits(rng, 1_000_000),
        "log-uniform 1e-25..1e25": log_uniform(rng, 4_500_000),
        "near powers of ten": near_powers_of_ten(),
        "near rounding boundaries": near_rounding_boundaries(rng, 200_000),
        "exact ties": ties,
        "special (subnormal, zero, nan, inf, integers)": special_values(rng),
        "sweep-like": sweep_like(rng, 300_000),
    }
    total = shortcut = 0
    for name, values in groups.items():
        assert_digits(values)
        total += values.size
        shortcut += _csv.shortcut_count(values)
    assert total >= 10**7
    assert _csv.SHORTCUT and shortcut >= 7 * 10**6, (shortcut, total)


def test_the_shortcut_takes_every_value_of_its_range():
    """The exact shortcut gives the digits of every normal double with 1e-18 <= |v| < 2^64 (so the sweeps' values
    never reach snprintf) and of nothing outside it."""
    rng = np.random.default_rng(5)
    inside = np.concatenate([log_uniform(rng, 1_000_000, 1e-18, 2.0**64), [1e-18, np.nextafter(2.0**64, 0)]])
    assert _csv.shortcut_count(inside) == inside.size
    outside = np.concatenate([log_uniform(rng, 100_000, 1e-300, np.nextafter(1e-18, 0)),
                              log_uniform(rng, 100_000, 2.0**64, 1e300), [np.nextafter(1e-18, 0), 2.0**64, 5e-324]])
    assert _csv.shortcut_count(outside) == 0


def test_snprintf_gives_pythons_digits_here():
    """The fallback, snprintf, alone (shortcut off) on the same kinds of values: correctly rounded on this platform."""
    rng = np.random.default_rng(7)
    for values in (random_bits(rng, 300_000), log_uniform(rng, 300_000), exact_ties(rng, 500),
                   near_rounding_boundaries(rng, 20_000), special_values(rng)[:: 7]):
        assert_digits(values, shortcut=False)


def test_snprintf_in_a_locale_with_a_decimal_comma_still_writes_a_point(tmp_path):
    """The fallback writes '.' whatever decimal point the C library's locale has (a program that called
    locale.setlocale): in a de_DE locale, built here with glibc's localedef, in a process of its own."""
    import shutil
    import subprocess
    import sys

    if shutil.which("localedef") is None:
        pytest.skip("no localedef (glibc) to build a locale with a decimal comma")
    made = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8", str(tmp_path / "de_DE.UTF-8")],
                          capture_output=True)
    if not (tmp_path / "de_DE.UTF-8").exists():
        pytest.skip(f"localedef could not build de_DE.UTF-8: {made.stderr.decode(errors='replace').strip()}")
    script = (
        "import locale, numpy as np\n"
        "from frontwheel import _csv\n"
        "locale.setlocale(locale.LC_NUMERIC, 'de_DE.UTF-8')\n"
        "assert locale.localeconv()['decimal_point'] == ','\n"
        "v = np.array([1.5, 1e-30, -2.5e40, 123456.789])\n"
        "print(repr(_csv.format_rows('g', [v], shortcut=False)))\n")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         env={**os.environ, "LOCPATH": str(tmp_path)})
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == repr("1.5\r\n1e-30\r\n-2.5e+40\r\n123456.789\r\n")


def test_formatting_releases_the_gil():
    """While one thread formats a large block, another runs Python: its longest pause is a small part of the call
    (with the GIL held through the call, it would be the whole call)."""
    x = np.random.default_rng(0).uniform(-1e3, 1e3, 3_000_000)
    span = {}

    def work():
        span["start"] = time.perf_counter()
        _csv.format_rows("g", [x], threads=1)
        span["stop"] = time.perf_counter()

    t = threading.Thread(target=work)
    stamps = []
    t.start()
    while t.is_alive():
        stamps.append(time.perf_counter())
    t.join()
    inside = [s for s in stamps if span["start"] <= s <= span["stop"]]
    gaps = np.diff([span["start"], *inside, span["stop"]])
    call = span["stop"] - span["start"]
    assert gaps.max() < 0.5 * call, (gaps.max(), call)


# --- the table: kinds, text cells, the fallback ---------------------------------------------------

TEXTS = ["", "ok", "a, b", 'say "no"', "line\nbreak", "cr\rhere", "crlf\r\n", " lead", "trail ", "tab\tin",
         "°θ±≥ beyond 95.0°", '"', ",", "''", "a;b", "\x00nul", "é"]


def random_table(rng, n):
    reasons = np.array(rng.choice(TEXTS, n).tolist(), dtype=object)
    floats = log_uniform(rng, n, 1e-20, 1e20)
    floats[rng.random(n) < 0.1] = np.nan
    floats[rng.random(n) < 0.05] = -0.0
    columns = ["L", floats, rng.uniform(-100, 100, n), rng.integers(-2**63, 2**63 - 1, n, dtype=np.int64),
               rng.random(n) < 0.5, rng.integers(0, 16, n).astype(np.int32), reasons, list(reasons[::-1]),
               np.full(n, np.inf), "R, quoted", reasons.astype(str)]
    kinds = ["s", "g", "g", "d", "d", "d", "s", "s", "g", "s", "s"]
    return columns, kinds


def todays_cell(v) -> str:
    """A number as the CLI's writer has made a cell of it (its _cell)."""
    return "" if not np.isfinite(v) else f"{v + 0.0:.10g}"


def csv_writer_rows(columns, kinds):
    """The reference for a table: csv.writer on rows of cells made as the CLI's writer made them."""
    n = next(len(c) for c in columns if not isinstance(c, str))
    out = io.StringIO()
    w = csv.writer(out)
    for k in range(n):
        row = []
        for col, kind in zip(columns, kinds):
            if isinstance(col, str):
                row.append(col)
            elif kind == "g":
                row.append(todays_cell(np.float64(col[k])))
            elif kind == "d":
                row.append(int(col[k]))
            else:
                row.append(col[k])
        w.writerow(row)
    return out.getvalue()


def test_a_table_is_csv_writers_text_compiled_and_in_python():
    """Numbers, integers (int64 extremes, bool), constant and per-row text with every character csv.writer quotes
    for: the compiled formatter, the pure-Python one and csv.writer itself give the same text."""
    rng = np.random.default_rng(11)
    columns, kinds = random_table(rng, 20_000)
    want = csv_writer_rows(columns, kinds)
    assert _csvfmt.format_rows(columns, kinds) == want
    assert _csvfmt.format_rows_python(columns, kinds) == want
    assert '"a, b"' in want and '"say ""no"""' in want and '"line\nbreak"' in want and '"cr\rhere"' in want


def test_without_the_extension_the_python_formatter_writes_the_same(monkeypatch):
    columns, kinds = random_table(np.random.default_rng(12), 3000)
    compiled, python, calls = _csvfmt.format_rows(columns, kinds), _csvfmt.format_rows_python, []
    monkeypatch.setattr(_csvfmt, "_csv", None)
    monkeypatch.setattr(_csvfmt, "format_rows_python", lambda *a: calls.append(a) or python(*a))
    assert _csvfmt.format_rows(columns, kinds) == compiled and calls


@pytest.mark.parametrize("n", [0, 1, 2, 3, 5, 1000, 65537])
def test_two_threads_write_the_same_bytes(n):
    rng = np.random.default_rng(n)
    columns, kinds = random_table(rng, n)
    one = _csvfmt.format_rows(columns, kinds, threads=1)
    assert _csvfmt.format_rows(columns, kinds, threads=2) == one == _csvfmt.format_rows(columns, kinds)
    ascii_only = [c for c, k in zip(columns, kinds) if k != "s"]  # the all-ASCII path as well
    ak = [k for k in kinds if k != "s"]
    assert (_csvfmt.format_rows(ascii_only, ak, threads=2) == _csvfmt.format_rows(ascii_only, ak, threads=1)
            == _csvfmt.format_rows_python(ascii_only, ak))


def test_bad_tables_are_refused_alike():
    for f in (_csvfmt.format_rows, _csvfmt.format_rows_python):
        with pytest.raises(ValueError, match="different numbers of rows|has 2 rows"):
            f([np.zeros(3), np.zeros(2)], "gg")
        with pytest.raises(ValueError, match="kind 'x'"):
            f([np.zeros(3)], "x")
        with pytest.raises(ValueError, match="one kind a column"):
            f([np.zeros(3)], "gg")
        with pytest.raises(TypeError, match="integers"):
            f([np.zeros(3)], "d")
        with pytest.raises(TypeError, match="expected str"):
            f([np.zeros(2), ["a", 3]], "gs")
        with pytest.raises(ValueError, match="no column gives the number of rows"):
            f(["L"], "s")
    with pytest.raises(ValueError, match="code 5 is not a cell's"):
        _csv.format_rows("s", [(np.array([0, 5]), [b"a"])])


# --- real sweeps: byte for byte what the CLI's writer writes ----------------------------------------

def cli_run(monkeypatch, tmp_path, argv, formatter="compiled"):
    """Run the CLI on argv with its formatter ``formatter`` ("compiled" on its default threads: one for
    a block under PARALLEL_MIN rows, "two threads" on every block, or
    "python": the pure-Python twin, csv.writer row by row, where the extension is not built); return the CSV's
    bytes and the blocks its writer formatted (columns, kinds)."""
    blocks = []
    with monkeypatch.context() as m:
        if formatter == "python":
            m.setattr(_csvfmt, "_csv", None)
        elif formatter == "two threads":
            m.setattr(_csvfmt, "PARALLEL_MIN", 1)
        real = cli.format_rows

        def recording(columns, kinds):
            blocks.append((columns, kinds))
            return real(columns, kinds)

        m.setattr(cli, "format_rows", recording)
        out = tmp_path / f"out-{formatter.replace(' ', '-')}.csv"
        assert cli.main([*argv, "--csv", str(out)]) == 0
    return out.read_bytes(), blocks


REAL_SWEEPS = {
    "sedan sweep, left": ["sweep", "sedan", "--travel", "-90:90:3", "--rack", "-40:40:2"],
    "sedan sweep, right, --ball-joint": ["sweep", "sedan", "--side", "right", "--ball-joint", "--travel",
                                         "-60:60:4", "--rack", "-30:30:3"],
    "sedan sweep, failures": ["sweep", "sedan", "--travel", "-400:400:25", "--rack", "-1500:1500:150"],
    "hmmwv (Pitman) sweep, left": ["sweep", "hmmwv", "--travel", "-100:100:5", "--pitman", "-50:50:2.5"],
    "hmmwv (Pitman) sweep, right, failures": ["sweep", "hmmwv", "--side", "right", "--travel", "-600:600:40",
                                              "--pitman", "-170:170:10"],
    "sedan loads, left": ["loads", "sedan", "--travel", "-80:80:10", "--rack", "-30:30:10", "--fz", "0:6000:1500",
                          "--fy", "-3000:3000:1500", "--wheel-weight", "242"],
    "sedan loads, right, failures": ["loads", "sedan", "--side", "right", "--travel", "-300:900:100", "--rack",
                                     "-900:900:300", "--fz", "3000:90000:29000", "--rolling", "50"],
    "hmmwv (Pitman) loads, both sides": ["loads", "hmmwv", "--travel", "-100:100:20", "--pitman", "-40:40:10",
                                         "--fz", "8000", "--fy", "-4000:4000:2000"],
    "hmmwv (Pitman) loads, right, failures": ["loads", "hmmwv", "--side", "right", "--travel", "-500:500:100",
                                              "--pitman", "-160:160:40", "--fz", "0:200000:50000"],
}


@pytest.mark.parametrize("name", REAL_SWEEPS)
def test_real_sweeps_are_byte_identical_to_the_python_writer(name, monkeypatch, tmp_path):
    """The Chrono Sedan and the HMMWV (Pitman steering), sweep and loads, both sides, states that fail with their
    reasons: the CLI's CSV written by the compiled formatter (on one thread, and on two) is the CSV
    the pure-Python writer (csv.writer, a row at a time, ten digits a number) writes, byte for byte."""
    argv = REAL_SWEEPS[name]
    written, blocks = cli_run(monkeypatch, tmp_path, argv)
    for formatter in ("two threads", "python"):
        assert cli_run(monkeypatch, tmp_path, argv, formatter)[0] == written, formatter
    header = [c[0] for c in blocks[0][0]]
    reasons = [r for columns, _ in blocks[1:] for r in columns[header.index("reason")]]
    if "failures" in name:
        assert any(reasons) and not all(reasons), "the case must have states that fail and states that do not"
    else:
        assert not any(reasons)
    if name.startswith("hmmwv"):
        assert "pitman_deg" in header
    g = np.concatenate([np.asarray(c, dtype=np.float64) for columns, kinds in blocks[1:]
                        for c, k in zip(columns, kinds) if k == "g"])
    finite = g[np.isfinite(g) & (g != 0)]
    assert _csv.shortcut_count(finite) >= 0.999 * finite.size  # the sweeps' numbers take the shortcut
