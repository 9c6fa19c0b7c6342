"""The generated C stands alone: its files in generated/ (the kernels, their header, the runtime they include)
compile as strict C99 without Python, NumPy or any other file, and a program linked against them gets the same
numbers as the ufuncs.  The program is built without the
run-time AVX2 clones (FW_NO_CLONES), so that it runs the default code path the ufuncs do not where the
machine has AVX2: the two are bit-identical by design, and this checks it (and halves the compile).  It is
built at -O1 (-Wmaybe-uninitialized is on from -O1; -Warray-bounds needs -O2's value ranges, and the toy
kernels of tests/test_emit_golden.py, from the same templates, are compiled at -O2 for it): the values are
the same at every level (no fp contraction, errno ignored), and -O2 would double the compile (16.6 s against
8.7 s alone on the 2-core CI machine)."""
import os
import shutil
import subprocess
import sysconfig

import numpy as np
import pytest

import frontwheel
from derive.emit import GENERATED
from derive.kernels import SPECS

CC = os.environ.get("CC") or (sysconfig.get_config_var("CC") or "cc").split()[0]
FLAGS = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O1", "-ffp-contract=off", "-DFW_NO_CLONES"]


def have_cc():
    return shutil.which(CC) is not None


def call_args(spec, n):
    """The same n samples for the C program and the ufunc: one array per input, a point (n, 3)."""
    comps = [np.array([1.0, -1.0, 1.0, -1.0, 1.0][:n]) if name == "u" else np.array([0.1 * (k + 1) * (i - 2) + 0.05 for i in range(n)])
             for k, name in enumerate(spec.components)]
    return spec.pack(comps)


@pytest.fixture(scope="module")
def program(tmp_path_factory):
    if not have_cc():
        pytest.fail(f"no C compiler ({CC}); the project needs one")
    d = tmp_path_factory.mktemp("c")
    n = 5
    lines = ['#include <stdio.h>', '#include <string.h>', '#include "frontwheel_kernels.h"', "int main(void) {"]
    for spec in SPECS:
        lines.append("  {")
        for name, arr in zip(spec.inputs, call_args(spec, n)):
            vals = [repr(float(v)) for v in arr.reshape(-1)]
            lines.append(f"    const double {name}[{arr.size}] = {{{', '.join(vals)}}};")
        lines.append(f"    double out[{n * spec.n_out}];")
        lines.append(f"    fw_{spec.name}({n}, {', '.join(spec.inputs)}, out);")
        lines.append(f'    for (int i = 0; i < {n * spec.n_out}; ++i) printf("%a\\n", out[i]);')
        if spec.n_out > 1:  # the component-major entry, at a stride past n: the same bits, counted as differing
            lines.append(f"    double outs[{(n + 1) * spec.n_out}];")
            lines.append(f"    fw_{spec.name}_strided({n}, {', '.join(spec.inputs)}, outs, {n + 1});")
            lines.append("    int differ = 0;")
            lines.append(f"    for (int i = 0; i < {n}; ++i) for (int q = 0; q < {spec.n_out}; ++q)")
            lines.append(f"      differ += memcmp(&outs[q * {n + 1} + i], &out[i * {spec.n_out} + q], sizeof(double)) != 0;")
            lines.append('    printf("%a\\n", (double)differ);')
        lines.append("  }")
    lines += ["  return 0;", "}"]
    (d / "main.c").write_text("\n".join(lines) + "\n")
    # the C files of generated/ alone, as a user takes them: nothing else is on the include path
    src = d / "generated"
    src.mkdir()
    for p in [*GENERATED.glob("*.c"), *GENERATED.glob("*.h")]:
        shutil.copy(p, src / p.name)
    exe = d / "main"
    cmd = [CC, *FLAGS, f"-I{src}", str(d / "main.c"), str(src / "frontwheel_kernels.c"), "-o", str(exe), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()
    return n, [float.fromhex(x) for x in out]


def test_c_program_matches_the_ufuncs(program):
    n, values = program
    pos = 0
    for spec in SPECS:
        args = call_args(spec, n)
        with np.errstate(invalid="ignore", divide="ignore"):  # out-of-domain samples are NaN in both
            expect = getattr(frontwheel, spec.name)(*args).reshape(-1)
        got = np.array(values[pos:pos + expect.size])
        pos += expect.size
        np.testing.assert_array_equal(got, expect, err_msg=spec.name)
        if spec.n_out > 1:
            assert values[pos] == 0, f"fw_{spec.name}_strided: {values[pos]:.0f} values differ from fw_{spec.name}'s"
            pos += 1
    assert pos == len(values)


def test_generated_c_includes_only_generated_files_and_the_c_library():
    """Every file a generated C file includes in quotes is in generated/: the directory is the whole C source."""
    import re

    names = {p.name for p in GENERATED.iterdir()}
    for p in [*GENERATED.glob("*.c"), *GENERATED.glob("*.h")]:
        for inc in re.findall(r'^\s*#\s*include\s+"([^"]+)"', p.read_text(encoding="utf-8"), flags=re.M):
            assert inc in names, f"generated/{p.name} includes {inc}, which is not in generated/"


def test_header_declares_every_kernel():
    text = (GENERATED / "frontwheel_kernels.h").read_text()
    for spec in SPECS:
        assert f"void fw_{spec.name}(size_t n, " in text
    assert "Python.h" not in text and "numpy" not in (GENERATED / "frontwheel_kernels.c").read_text()
