"""frontwheel.equations: the audit record of each equation, for users."""
import numpy as np
import pytest

import frontwheel


def test_every_audited_equation_is_registered():
    from derive.paper import all_lost, all_records

    assert list(frontwheel.equations) == sorted(r.number for r in all_records() + all_lost())
    assert {1, 2, 3, 4, 5, 6, 7} <= set(frontwheel.equations)


def test_record_fields():
    eq = frontwheel.equations[7]
    assert eq.name == "wheel_from_road"
    assert eq.verdict == "verified-after-ocr-fix"
    assert eq.kernel is frontwheel.wheel_from_road
    assert "one-column-matrix" in eq.ocr_fixes
    assert r"\cos" in eq.latex and eq.printed_latex["expanded"]


def test_kernel_of_each_equation_runs():
    """Scalars at 1.0; points (a (3) core dimension) at distinct places."""
    for n, eq in frontwheel.equations.items():
        cores = eq.kernel.signature.split("->")[0].split(",") if eq.kernel.signature else ["()"] * eq.kernel.nin
        args = [np.array([0.1, 0.2, 0.3]) * (k + 1) if c == "(3)" else 1.0 for k, c in enumerate(cores)]
        assert np.all(np.isfinite(eq.kernel(*args))), n


def test_unknown_equation_is_a_clear_key_error():
    with pytest.raises(KeyError, match="not in the registry"):
        frontwheel.equations[99]


def test_numpy_backend_has_the_same_names():
    import frontwheel.numpy as fnp

    assert set(fnp.__all__) == set(frontwheel.KERNELS)
    for name in frontwheel.KERNELS:
        assert callable(getattr(fnp, name))


def test_each_equation_lists_every_kernel_that_implements_it():
    """The registry's kernels per equation come from the kernel specs: every spec and every solver citing (n),
    in the order they are emitted (derive.kernels.implementing)."""
    from derive.kernels import SOLVERS, SPECS

    for n, eq in frontwheel.equations.items():
        assert eq.kernel_names == tuple(s.name for s in SPECS + SOLVERS if n in s.equations), n
    assert "closure_jacobian" in frontwheel.equations[2].kernel_names
    assert frontwheel.equations[2].kernel is frontwheel.lower_arm_frame


def test_the_registry_and_the_kernel_docstrings_cite_the_same_equations():
    """Each compiled kernel's docstring names the equations it implements ('Irie & Ueda (1967), equation (2),
    (3), ...'); the registry lists the kernel under exactly those equations (the closure's Newton solvers too)."""
    import re

    for name in frontwheel.KERNELS:
        doc = getattr(frontwheel, name).__doc__
        cited = {int(n) for n in re.findall(r"\((\d+)\)", re.search(r"Irie & Ueda \(1967\), equations? ([^;]*);", doc).group(1))}
        listed = {n for n, eq in frontwheel.equations.items() if name in eq.kernel_names}
        assert listed == cited, (name, sorted(listed), sorted(cited))
    assert {"closure_newton_wheel", "closure_newton_ball"} <= set(frontwheel.equations[10].kernel_names)
