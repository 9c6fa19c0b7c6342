"""The fixed C runtime on its own: derive/templates/c/frontwheel_runtime.h and frontwheel_inverse.h (the sources
`make derive` copies into generated/), with the numbers derive writes into generated/frontwheel_trig.h, compiled
without the kernels into tests/c/test_runtime.c, a C program that checks each function on both types against
known values (it prints what fails and exits 1).  Built as strict C99 with every warning an error, at -O0 and -O2,
with the target clones and without (FW_NO_CLONES), in the strict build and in the fast one; and its table of known
values recomputed here at 40 digits."""
import math
import os
import re
import shutil
import subprocess
import sysconfig
from pathlib import Path

import mpmath
import numpy as np
import pytest

from derive.emit import GENERATED, TEMPLATES

ROOT = Path(__file__).resolve().parents[1]
PROGRAM = ROOT / "tests" / "c" / "test_runtime.c"
CC = os.environ.get("CC") or (sysconfig.get_config_var("CC") or "cc").split()[0]
STRICT_C99 = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror"]
BUILDS = {"strict": ["-ffp-contract=off"], "fast": ["-DFW_FAST", "-ffp-contract=fast", "-fno-trapping-math"]}
CLONES = {"clones": [], "no-clones": ["-DFW_NO_CLONES"]}


@pytest.mark.parametrize("clones", list(CLONES))
@pytest.mark.parametrize("opt", ["-O0", "-O2"])
@pytest.mark.parametrize("build", list(BUILDS))
def test_runtime_alone_computes_the_known_values(tmp_path, build, opt, clones):
    if shutil.which(CC) is None:
        pytest.fail(f"no C compiler ({CC}); the project needs one")
    exe = tmp_path / "test_runtime"
    cmd = [CC, *STRICT_C99, opt, *BUILDS[build], *CLONES[clones], f"-I{TEMPLATES / 'c'}", f"-I{GENERATED}", str(PROGRAM),
           "-o", str(exe), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"
    run = subprocess.run([str(exe)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout
    checks = int(re.search(r"(\d+) checks, 0 failed", run.stdout).group(1))
    assert checks > 800, run.stdout


def test_runtime_sources_include_only_themselves_and_the_numbers():
    """What the runtime includes in quotes is the runtime's own files and frontwheel_trig.h: the kernels' header is
    not among them (the runtime stands without the kernels)."""
    for name in ("frontwheel_runtime.h", "frontwheel_inverse.h"):
        text = (TEMPLATES / "c" / name).read_text(encoding="utf-8")
        assert set(re.findall(r'#include "([^"]+)"', text)) <= {"frontwheel_inverse.h", "frontwheel_trig.h"}, name


def known_values():
    """The rows of the program's table KNOWN: (function, a, b, (hi, lo) at (a, b), (hi, lo) at (a, b) rounded to float)."""
    text = PROGRAM.read_text(encoding="utf-8")
    body = text[text.index("KNOWN[] = {"):text.index("};", text.index("KNOWN[] = {"))]
    rows = re.findall(r'\{"(\w+)", ([^,]+), ([^,]+), \{\{([^,]+), ([^}]+)\}, \{([^,]+), ([^}]+)\}\}\}', body)

    def value(s):
        s = s.strip()
        if s.lstrip("-") in ("INFINITY", "NAN"):
            return math.copysign(math.inf if s.lstrip("-") == "INFINITY" else math.nan, -1.0 if s[0] == "-" else 1.0)
        return float.fromhex(s) if "0x" in s else float(s)

    return [(f, value(a), value(b), (value(h), value(l)), (value(fh), value(fl))) for f, a, b, h, l, fh, fl in rows]


def single(x):
    """x rounded to float (past its range: infinite, as C's conversion gives it)."""
    with np.errstate(over="ignore"):
        return float(np.float32(x))


def test_the_known_values_are_the_exact_ones():
    """Each row's hi + lo is the exact value of the function at its arguments, to double-double precision, and the
    second pair the same at the arguments rounded to float (the float functions' values; sin and cos of a value
    past float's range NaN); at a zero or infinite argument (C99 Annex F's special cases) hi is the exact value
    rounded to the type, and lo 0."""
    rows = known_values()
    assert len(rows) > 100 and {r[0] for r in rows} == {"atan2", "atan", "asin", "acos", "sin", "cos"}
    exact = {"atan2": mpmath.atan2, "atan": mpmath.atan, "asin": mpmath.asin, "acos": mpmath.acos, "sin": mpmath.sin,
             "cos": mpmath.cos}
    plain = {"atan2": math.atan2, "atan": math.atan, "asin": math.asin, "acos": math.acos}
    for f, a, b, *pairs in rows:
        for is_float, (hi, lo) in enumerate(pairs):
            args = tuple(single(v) if is_float else v for v in ((a, b) if f == "atan2" else (a,)))
            where = (f, args, "float" if is_float else "double")
            if f in plain and any(v == 0 or math.isinf(v) for v in args):
                want = plain[f](*args)
                want = single(want) if is_float else want
                assert (hi, lo) == (want, 0.0) and math.copysign(1, hi) == math.copysign(1, want), where
            elif any(math.isinf(v) for v in args):
                assert math.isnan(hi) and math.isnan(lo), where
            else:
                with mpmath.workdps(40):
                    e = exact[f](*(mpmath.mpf(v) for v in args))
                    assert hi == float(e) and lo == float(e - mpmath.mpf(hi)), where
