"""Golden tests of the generator: toy kernel specs rendered through every kernel template.

The toys cover a scalar kernel, point inputs, a 3x3 gufunc, a side sign (u), a trig kernel on the
fused path (with an inverse function: the algebra type's own) and one on the pre-pass path, a kernel with an unused input, and a Newton solver.  Their rendering is
compared byte for byte with tests/golden/; a template or lowering change shows here as a small
diff of toy kernels rather than of the real ones.  After an intended change, regenerate and
review the golden files with

    .venv/bin/python -m pytest tests/test_emit_golden.py --update-golden
    git diff tests/golden/

The other tests check what a golden file cannot: StrictUndefined, determinism across hash seeds,
that the toy C compiles as strict C99 (and computes the toy expressions, through ctypes) and that
the toy NumPy module computes them (against sympy.lambdify).
"""
from __future__ import annotations

import ctypes
import json
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import jinja2
import numpy as np
import pytest
import sympy

from derive import emit
from derive.kernels import KernelSpec, SolverSpec
from derive.symbols import sym

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = Path(__file__).resolve().parent / "golden"
CC = os.environ.get("CC") or (sysconfig.get_config_var("CC") or "cc").split()[0]
# -O2: the toy C is small, and -O2's value-range pass is what finds out-of-bounds indices (-Warray-bounds)
STRICT_C99 = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2", "-ffp-contract=off"]

V, l_L, l_P, u, psi, phi, eps, phi_kh = (sym(n) for n in ("V", "l_L", "l_P", "u", "psi", "phi", "eps", "phi_kh"))
x_a, y_a, z_a = sym("x_a"), sym("y_a"), sym("z_a")
P, Q = sympy.Matrix([sym(f"{c}_p") for c in "xyz"]), sympy.Matrix([sym(f"{c}_q") for c in "xyz"])


def toy(name, inputs, expr, out_shape=(), **kw):
    return KernelSpec(name=name, equations=kw.pop("equations", (1,)), summary=f"Toy {name.replace('_', ' ')}.",
                      inputs=inputs, expr=expr, out_shape=out_shape, out_unit=kw.pop("out_unit", "1"),
                      out_doc=kw.pop("out_doc", f"the toy {name}"), input_notes=kw.pop("input_notes", None),
                      points=kw.pop("points", ()), sample=kw.pop("sample", None), solves=None).check()


TOYS = (
    toy("scalar", ("V", "l_L"), V**2 / l_L + sympy.sqrt(l_L) + sympy.Rational(1, 3) * V, out_unit="m/s^2",
        equations=(98,)),  # not audited: the docstring says so
    toy("points", ("p", "q"), (Q - P) / sympy.sqrt((Q - P).dot(Q - P)), (3,), points=("p", "q"),
        out_doc="(...,3) unit vector from P to Q (quote \" and backslash \\ escaped; */ inside a comment)"),
    toy("matrix", ("x_a", "y_a", "z_a", "l_L"), sympy.Matrix([x_a, y_a, z_a]) * sympy.Matrix([[x_a, y_a, z_a]]) / l_L**2,
        (3, 3), out_doc="(...,3,3) outer product A A^T / l_L² (non-ASCII stays UTF-8)??!"),
    toy("side", ("l_L", "l_P", "u"), u * l_P / l_L - 1, out_unit="1"),
    # (an inverse function: both paths call fw_algebra_atan2, float in the fast build)
    toy("trig_fused", ("psi", "phi"), sympy.Matrix([sympy.cos(psi) * sympy.cos(phi), sympy.sin(psi) * sympy.cos(phi),
                                                    sympy.atan2(sympy.sin(phi), sympy.cos(psi))]), (3,), input_notes={"psi": "toy roll angle"}),
    toy("trig_prepass", ("eps", "phi_kh", "l_L"), l_L * sympy.sin(eps) * sympy.cos(phi_kh) + sympy.sin(phi_kh), (),
        sample={"eps": (1.35, 1.4), "phi_kh": (1.2, 1.6), "l_L": (0.3, 0.5)}, out_unit="m"),
    toy("unused", ("V", "psi", "l_L"), V * l_L + 2),
    toy("rows", ("x_a", "y_a", "l_L"), sympy.Matrix([[x_a, y_a, l_L], [y_a * l_L, x_a - y_a, 1]]), (2, 3),
        out_doc="(...,2,3) a matrix that is neither 3 by 3 nor square (the road forces' (4,3) layout)"),
    toy("pair", ("x_a", "l_L"), sympy.Matrix([x_a / l_L, x_a * l_L]), (2,), out_doc="(...,2) a vector of two"),
    # a Newton solver's two kernels: the residuals (x^2 - l_L, y - 1), their step (its x part not finite at x = 0,
    # its y part finite), and the check (the residuals and the Jacobian's determinant 2x)
    toy("newton_step", ("x_a", "y_a", "l_L"), sympy.Matrix([-(x_a**2 - l_L) / (2 * x_a), 1 - y_a]), (2,),
        out_doc="(...,2) the Newton step"),
    toy("newton_check", ("x_a", "y_a", "l_L"), sympy.Matrix([x_a**2 - l_L, y_a - 1, 2 * x_a]), (3,),
        out_doc="(...,3) the residuals and det J"),
)
SOLVERS = (SolverSpec("newton", "Toy Newton solver.", TOYS[-2], TOYS[-1]),)
VERDICTS = {1: "verified"}


def render():
    return emit.render_kernels(TOYS, VERDICTS, solvers=SOLVERS)


# The golden files: every rendered template's output.  The fixed files a backend copies (the C runtime) are the
# same for any specs, and are compiled with the toys and tested on their own (tests/test_c_runtime.py).
GOLDEN_FILES = sorted(path for b in emit.BACKENDS for path, _ in b.artefacts)


@pytest.fixture(scope="module")
def rendered(update_golden):
    files = render()
    if update_golden:
        GOLDEN.mkdir(exist_ok=True)
        for stale in GOLDEN.iterdir():
            if stale.name not in GOLDEN_FILES:
                stale.unlink()
        emit.write({name: files[name] for name in GOLDEN_FILES}, GOLDEN)
    return files


def test_toys_cover_what_they_claim():
    lowered = {s.name: emit.lower(s) for s in TOYS}
    kernels = {s.name: emit.Kernel(s, lowered[s.name], None, ()) for s in TOYS}
    assert kernels["points"].points == ("p", "q") and kernels["matrix"].spec.out_shape == (3, 3)
    assert kernels["side"].spec.has_side
    assert kernels["rows"].spec.out_shape == (2, 3) and kernels["pair"].spec.out_shape == (2,)
    assert lowered["trig_fused"].trig and not kernels["trig_fused"].prepass
    trig_fused = next(s for s in TOYS if s.name == "trig_fused")
    assert any(isinstance(e, sympy.atan2) for e in sympy.preorder_traversal(trig_fused.expr))  # an inverse function
    assert lowered["trig_prepass"].trig and kernels["trig_prepass"].prepass
    assert lowered["trig_prepass"].unused == ("cos_eps",)
    assert lowered["unused"].unused_inputs == ("psi",)


def test_every_kernel_template_is_rendered():
    assert set(render()) == {path for b in emit.BACKENDS for path, _ in b.files}


def test_copied_files_are_their_sources_after_the_banner():
    """The C runtime's fixed files reach generated/ as they are in derive/templates/c/, after a banner line."""
    files = render()
    for b in emit.BACKENDS:
        for path, name in b.copies:
            banner, _, rest = files[path].partition("\n")
            assert rest == (emit.TEMPLATES / b.template(name)).read_text(encoding="utf-8"), path
            assert f"derive/templates/{b.template(name)}" in banner and "do not edit" in banner
    assert {path for path, _ in emit.C.copies} == {"frontwheel_runtime.h", "frontwheel_inverse.h"}


@pytest.mark.parametrize("name", GOLDEN_FILES)
def test_golden(rendered, name):
    golden = GOLDEN / name
    assert golden.exists(), f"{golden} missing: run pytest {__file__} --update-golden"
    assert rendered[name] == golden.read_text(encoding="utf-8"), (
        f"tests/golden/{name} differs from the rendering of the toy specs; if intended, run "
        f"`pytest tests/test_emit_golden.py --update-golden` and review `git diff tests/golden/`")


def test_templates_are_strict():
    env = emit.environment()
    assert env.undefined is jinja2.StrictUndefined
    assert env.trim_blocks and env.lstrip_blocks and env.keep_trailing_newline
    with pytest.raises(jinja2.UndefinedError):  # a missing context variable
        env.get_template("c/kernels.c.j2").render(banner="b", backend=emit.C, kernels=[])
    spec = TOYS[0]
    low = emit.lower(spec)
    k = emit.Kernel(spec, low, emit.NUMPY.code(low), ())
    with pytest.raises(jinja2.UndefinedError):  # a missing attribute of a kernel
        env.from_string('{% import "macros.j2" as m %}{{ m.docstring(k) }}{{ k.spec.no_such_field }}').render(k=k)


@pytest.fixture(scope="module", autouse=True)
def other_seed():
    """The toys rendered by a second interpreter under another hash seed: started before the first
    test, so that it runs beside the others, and read by the determinism test."""
    code = ("import sys, json; sys.path.insert(0, 'tests'); from test_emit_golden import render; "
            "print(json.dumps(render()))")
    proc = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT, env=dict(os.environ, PYTHONHASHSEED="4242"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    yield proc
    if proc.poll() is None:
        proc.kill()
        proc.communicate()


def lambdified(spec):
    f = sympy.lambdify(spec.symbols, sympy.Matrix(spec.outputs), "mpmath")
    return lambda *comps: np.array([[float(v) for v in f(*[float(c[i]) for c in comps])] for i in range(len(comps[0]))])


def samples(spec, n, seed=0):
    """One array per component: u alternating ±1, the prepass toy in its sampling range, angles
    within ±1.2 (small ones take the inline path, large ones the reduction), lengths 0.2-0.5."""
    rng = np.random.default_rng(seed)
    out = []
    for c in spec.components:
        lo, hi = (spec.sample or {}).get(c, (-1.2, 1.2) if c in ("psi", "phi") else (0.2, 0.5))
        out.append(np.where(np.arange(n) % 2, 1.0, -1.0) if c == "u" else rng.uniform(lo, hi, n))
    return out


@pytest.fixture(scope="module")
def toy_library(rendered, tmp_path_factory):
    if shutil.which(CC) is None:
        pytest.fail(f"no C compiler ({CC}); the project needs one")
    d = tmp_path_factory.mktemp("toy_c")
    emit.write(rendered, d)
    lib = d / "toy_kernels.so"
    cmd = [CC, *STRICT_C99, "-fPIC", "-shared", f"-I{d}", str(d / "frontwheel_kernels.c"), "-o", str(lib), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"
    return d, ctypes.CDLL(str(lib))


def test_toy_c_compiles_as_strict_c99_also_fast(toy_library):
    d, _ = toy_library
    cmd = [CC, *STRICT_C99, "-DFW_FAST", "-c", f"-I{d}", str(d / "frontwheel_kernels.c"), "-o", str(d / "fast.o")]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"


def test_kernels_without_trig_compile_warning_free(tmp_path):
    """A file of kernels none of which has an angle input leaves the runtime's block functions uncalled: no
    warning for that (-Werror), in both builds."""
    files = emit.render_kernels(tuple(s for s in TOYS if not emit.lower(s).trig), VERDICTS)
    emit.write(files, tmp_path)
    for extra in ([], ["-DFW_FAST"], ["-DFW_NO_CLONES"]):
        cmd = [CC, *STRICT_C99, *extra, "-c", f"-I{tmp_path}", str(tmp_path / "frontwheel_kernels.c"), "-o",
               str(tmp_path / "k.o")]
        res = subprocess.run(cmd, capture_output=True, text=True)
        assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"


def test_toy_ufunc_glue_compiles(toy_library):
    d, _ = toy_library
    inc = [f"-I{sysconfig.get_paths()['include']}", f"-I{np.get_include()}", f"-I{d}"]
    # -Wno-missing-field-initializers: the module's PyModuleDef names its leading fields only (the CPython idiom).
    cmd = [CC, "-std=c99", "-Wall", "-Wextra", "-Werror", "-Wno-missing-field-initializers", "-fsyntax-only", *inc,
           str(d / "frontwheel_ufuncs.c")]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"


def test_toy_c_solver_follows_the_rule(toy_library):
    """From x = 1 and -1 it converges to ±sqrt(l_L), y to 1; from x = 0 the step's x part is not finite: its y
    part is taken, x stays, and the sample stops as stuck; with 0 iterations the start is checked as it is;
    more than one block of 256, and no flag left raised by the division by zero."""
    _, lib = toy_library
    n = 300
    x = np.tile([1.0, 0.0, -1.0], n // 3)
    y = np.tile([0.0, 5.0, 0.0], n // 3)
    l_l = np.linspace(0.3, 0.5, n)
    out = np.empty((n, 6))
    f = lib.fw_newton
    f.restype = None
    ptr = lambda a: np.ascontiguousarray(a, dtype=np.float64).ctypes.data_as(ctypes.POINTER(ctypes.c_double))  # noqa: E731
    keep = [np.ascontiguousarray(a, dtype=np.float64) for a in (x, y, l_l, np.full(n, 1e-15), np.full(n, 1e-9))]
    for limit in (25.0, 0.0):
        lim = np.full(n, limit)
        f(ctypes.c_size_t(n), *[a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in keep], ptr(lim),
          out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        start = x == 0
        if limit == 0.0:
            np.testing.assert_array_equal(out[:, :2], np.stack([x, y], axis=1))
            assert not out[:, 5].any()
            continue
        np.testing.assert_allclose(out[~start, 0], np.sign(x[~start]) * np.sqrt(l_l[~start]), rtol=1e-15)
        assert (out[~start, 1] == 1.0).all() and not out[~start, 5].any()
        assert (np.abs(out[~start, 2:4]) <= 1e-15).all()
        assert (out[start, 0] == 0.0).all() and (out[start, 1] == 1.0).all() and (out[start, 5] == 1.0).all()
        np.testing.assert_array_equal(out[start, 2], -l_l[start])


@pytest.mark.parametrize("spec", TOYS, ids=[s.name for s in TOYS])
def test_toy_c_computes_the_expression(toy_library, spec):
    _, lib = toy_library
    n = 300  # more than one block of FW_BLOCK = 256
    comps = samples(spec, n)
    args = [np.ascontiguousarray(a, dtype=np.float64) for a in spec.pack(comps)]
    out = np.empty(n * spec.n_out)
    f = getattr(lib, f"fw_{spec.name}")
    f.restype = None
    f(ctypes.c_size_t(n), *[a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in args],
      out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
    np.testing.assert_allclose(out.reshape(n, spec.n_out), lambdified(spec)(*comps), rtol=1e-14, atol=1e-15)
    if spec.has_side:
        bad = [np.full(1, 0.5) if c == "u" else np.full(1, 0.3) for c in spec.components]
        f(ctypes.c_size_t(1), *[np.ascontiguousarray(a).ctypes.data_as(ctypes.POINTER(ctypes.c_double))
                                for a in spec.pack(bad)], out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        assert np.isnan(out[0])


@pytest.fixture(scope="module")
def toy_numpy(rendered):
    ns = {"__name__": "toy_numpy_kernels"}
    exec(compile(rendered["numpy_kernels.py"], "numpy_kernels.py", "exec"), ns)
    return ns


@pytest.mark.parametrize("spec", TOYS, ids=[s.name for s in TOYS])
def test_toy_numpy_computes_the_expression(toy_numpy, spec):
    comps = samples(spec, 7)
    got = toy_numpy[spec.name](*spec.pack(comps))
    assert got.shape == (7,) + spec.out_shape
    np.testing.assert_allclose(got.reshape(7, spec.n_out), lambdified(spec)(*comps), rtol=1e-14, atol=1e-15)
    doc = toy_numpy[spec.name].__doc__
    assert doc.startswith(spec.summary + "\n") and "\n    Returns\n    -------\n" in doc
    if spec.has_side:
        assert np.isnan(toy_numpy[spec.name](*spec.pack([np.full(1, 0.5) for _ in spec.components]))).all()


def test_docstrings_escape_for_c_and_python(rendered, toy_numpy):
    """The same text in the NumPy docstring, the header comment and the ufunc's C string."""
    out_doc = TOYS[1].out_doc
    assert out_doc in toy_numpy["points"].__doc__
    assert out_doc.replace("*/", "* /") in rendered["frontwheel_kernels.h"]
    assert emit.c_string(out_doc)[1:-1] in rendered["frontwheel_ufuncs.c"].replace('\\n"\n    "', "\\n")
    assert emit.c_string("l_L² ??!") == '"l_L² ?\\?!"'


def test_operation_counts_are_stated():
    low = emit.lower(TOYS[3])  # u * l_P / l_L - 1
    assert dict(low.ops) == {"mul": 1, "div": 1, "sub": 1} and low.n_ops == 3
    files = render()
    assert "/* side: eq. 1.  3 operations after CSE: 1 div, 1 mul, 1 sub. */" in files["frontwheel_kernels.c"]
    assert "    # 3 operations after CSE: 1 div, 1 mul, 1 sub.\n" in files["numpy_kernels.py"]


# Last, so that the other interpreter (started with the module) has had the other tests' time.
def test_rendering_is_deterministic_across_hash_seeds(rendered, other_seed):
    assert render() == rendered
    out, err = other_seed.communicate(timeout=300)
    assert other_seed.returncode == 0, err
    assert json.loads(out) == rendered


def test_staging_splits_the_algebra_at_its_inverse_functions():
    """staging() of a CSE'd algebra: the arguments' temporaries first, the calls, the rest in terms of their
    results; None without an inverse function, with one inside another's argument (also through a temporary), with a
    result in a sum or product of more than two terms, or with more values to keep between the passes than
    STAGED_LIVE_MAX."""
    import sympy

    from derive.emit.lower import STAGED_LIVE_MAX, staging

    a, b, c = sympy.symbols("a b c", real=True)
    sin_a = sympy.Symbol("sin_a", real=True)
    t0, t1 = sympy.symbols("t0 t1", real=True)
    temps = [(t0, a * b), (t1, c + t0)]
    st = staging(temps, [sympy.atan2(t0, c) * t1 + sin_a], (a, b, c))
    assert [t for t, _ in st.first] == [t0] and [t for t, _ in st.second] == [t1]
    (r, call), = st.calls
    assert call.func == sympy.atan2 and [e for _, e in st.args] == [t0, c] and call.args == tuple(n for n, _ in st.args)
    assert st.live == (sin_a, t0)  # t0 for t1 in the last pass; sin_a computed in the first; a, b, c read again
    assert st.outputs == (r * t1 + sin_a,)
    assert staging(temps, [t1 * a], (a, b, c)) is None
    assert staging([], [sympy.atan2(sympy.asin(a), b)], (a, b)) is None
    assert staging([(t0, sympy.atan2(a, b))], [sympy.asin(t0), c * t0], (a, b, c)) is None  # nested through t0
    assert staging([], [sympy.atan2(a, b) * b * c], (a, b, c)) is None  # a product of three terms
    assert staging([], [sympy.atan2(a, b) * c], (a, b, c)) is not None
    many = sympy.symbols(f"s0:{STAGED_LIVE_MAX + 1}", real=True)
    trig = [sympy.Symbol(f"sin_{s}", real=True) for s in many]
    assert staging([], [sympy.asin(a), *trig], (a,)) is None
    assert staging([], [sympy.asin(a), *trig[:-1]], (a,)).live == tuple(sorted(trig[:-1], key=lambda x: x.name))
