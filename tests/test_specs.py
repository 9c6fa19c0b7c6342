"""Kernel specs come from their model functions, and every input has one physical domain."""
import pytest
import sympy

from derive.kernels import INTERNAL, SPECS, kernel
from derive.model import frames, geometry, symbolic
from derive.symbols import ANY_ANGLE, BY_NAME, DOMAINS, FULL_LOCK, sym

def _model_functions():
    """Every model function of every module of derive/model (discovered, as the kernels' are)."""
    import importlib
    import pkgutil

    import derive.model

    modules = [importlib.import_module(f"derive.model.{m.name}") for m in pkgutil.iter_modules(derive.model.__path__)]
    return {name: f for m in modules for name, f in vars(m).items() if hasattr(f, "inputs") and hasattr(f, "outputs")}


MODELS = _model_functions()
RENAMED = {"x_e_p": "x_e", "y_e_p": "y_e"}


# (the closure's family and the equations of motion are derive.kernels' own specs, not one model function's each)
@pytest.mark.parametrize("spec", [s for s in SPECS if not s.name.startswith(("closure_", "eom_")) and s.name not in INTERNAL],
                         ids=lambda s: s.name)
def test_spec_is_its_model_functions_interface(spec):
    assert spec.name in MODELS, f"no model function named {spec.name} in derive/model"
    model = MODELS[spec.name]
    assert spec.inputs == tuple(RENAMED.get(n, n) for n in model.inputs)
    assert spec.summary == model.__doc__.strip().splitlines()[0]
    assert spec.points == model.points
    # one unit, or (the member loads: forces and moments) each of the outputs' units once, in order
    units = ", ".join(dict.fromkeys(BY_NAME[n].unit for n in model.outputs)) if model.outputs[0] in BY_NAME else "m"
    assert spec.out_unit == units
    assert BY_NAME[model.outputs[0]].meaning.rstrip(".") in spec.out_doc if model.outputs[0] in BY_NAME else True


def test_every_internal_kernel_exists_and_says_what_checks_it():
    names = {s.name for s in SPECS}
    assert set(INTERNAL) <= names and all(len(why) > 40 for why in INTERNAL.values())
    assert all(s.returns == () for s in SPECS if s.name in INTERNAL)


def test_every_kernel_input_has_a_physical_domain():
    for spec in SPECS:
        for c in spec.components:
            if c != "u":
                lo, hi = spec.domain(c)
                assert lo < hi, (spec.name, c)


def test_every_domain_is_used():
    from derive.equations import derivations

    used = {c for s in SPECS for c in s.components}
    used |= {v.name for d in derivations().values() for v in d.domains}
    assert set(DOMAINS) <= used, sorted(set(DOMAINS) - used)


def test_test_ranges_widen_only_where_stated():
    by = {s.name: s for s in SPECS}
    assert by["lower_arm_angle"].test_range("theta_L") == DOMAINS["theta_L"]  # physical only
    assert by["wheel_frame"].test_range("alpha") == ANY_ANGLE  # any angle
    assert by["kingpin_rotation_angle"].test_range("alpha") == FULL_LOCK  # widened, and said so
    assert by["ground_camber"].test_range("sigma") == (-0.5, 0.5)  # widened, and said so
    assert by["closure_joints"].test_range("theta_L") == by["closure_joints"].sample["theta_L"]


def test_model_function_with_an_input_replaced():
    e = geometry.spindle_direction_kingpin(alpha_K=sympy.Integer(0))
    assert e == geometry.spindle_direction_kingpin().xreplace({sym("alpha_K"): 0})
    assert frames.wheel_frame(sigma=0) == frames.wheel_frame().xreplace({sym("sigma"): 0})


def test_symbolic_refuses_what_is_not_the_papers():
    with pytest.raises(ValueError, match="not in the symbol table"):
        @symbolic
        def f(alpha, not_a_symbol) -> "alpha_R":
            """x"""
            return alpha
    with pytest.raises(ValueError, match="return annotation"):
        @symbolic
        def g(alpha):
            """x"""
            return alpha
    with pytest.raises(ValueError, match="neither a symbol nor a point"):
        @symbolic
        def h(alpha) -> "no_such_output":
            """x"""
            return alpha
    with pytest.raises(ValueError, match="docstring"):
        @symbolic
        def k(alpha) -> "alpha_R":
            return alpha


def test_a_kernel_whose_expression_uses_a_symbol_it_does_not_take_is_refused():
    @symbolic
    def leaky(alpha) -> "alpha_R":
        """Uses σ without taking it."""
        return alpha + sym("sigma")

    with pytest.raises(ValueError, match="not among its inputs"):
        kernel(leaky, 8)


def test_a_derivation_sampling_a_quantity_without_a_domain_is_refused():
    """The audit never samples a length as if it were an angle: a variable needs a physical domain."""
    from derive.equations import Derivation

    assert BY_NAME["x_R"].domain is None  # a road-frame coordinate: never sampled as an input
    d = Derivation(99, "test", "a quantity with no domain", {"value": sym("r") - sym("x_R")})
    with pytest.raises(ValueError, match="no physical domain for \\['x_R'\\]"):
        d.domains


def test_a_quoted_or_misspelt_point_annotation_is_not_read_as_a_scalar():
    @symbolic
    def quoted(a: "Point", l_P) -> "p":  # noqa: F821 - the string form of the annotation
        """A point annotated with a string."""
        return l_P * a

    assert quoted.points == ("a",)
    with pytest.raises(ValueError, match="only annotation"):
        @symbolic
        def misspelt(a: "Pt", l_P) -> "p":  # noqa: F821
            """A misspelt annotation."""
            return l_P * a


def test_cross_checks_come_in_the_same_order_whatever_imported_them_first():
    import importlib
    import sys

    import derive.checks as checks

    before = [c.name for c in checks.registered()]
    saved = {n: m for n, m in sys.modules.items() if n.startswith("derive.checks")}
    try:
        for n in list(saved):
            del sys.modules[n]
        fresh = importlib.import_module("derive.checks")
        importlib.import_module("derive.checks.parity")  # the last module by name, imported first
        assert [c.name for c in fresh.registered()] == before
    finally:
        for n in [n for n in sys.modules if n.startswith("derive.checks")]:
            del sys.modules[n]
        sys.modules.update(saved)


def test_compare_refuses_a_quantity_without_a_domain():
    from derive.compare import compare

    with pytest.raises(ValueError, match="x_R \\[m\\] has no sampling domain"):
        compare("x", sym("x_R"), 0, {sym("x_R")})


def _units(text):
    """The units a unit string lists: 'm, m^3/rad^3; 1' -> {'m', 'm^3/rad^3', '1'}."""
    import re

    return {x.strip() for x in re.split(r"[,;|]", text) if x.strip()}


def test_each_docstrings_returns_line_states_its_units_once():
    """The returns line of a kernel's docstring is '<out_doc> [<out_unit>]' (derive/templates/macros.j2): the
    doc must not end with the unit the line ends with ('xyz [m] [m]'), and a unit the doc gives one of the
    values in brackets must be among the units the line ends with."""
    import re

    from derive.kernels import SOLVERS

    for spec in SPECS + SOLVERS:
        doc = spec.out_doc
        last = re.search(r"\[([^\]]*)\]\s*$", doc)
        assert not (last and _units(last.group(1)) == _units(spec.out_unit)), f"{spec.name}: '{doc[-40:]} [{spec.out_unit}]'"
        stated = {u for m in re.findall(r"\[([^\]]*)\]", doc) for u in _units(m)}
        assert stated <= _units(spec.out_unit), (spec.name, sorted(stated - _units(spec.out_unit)), spec.out_unit)
