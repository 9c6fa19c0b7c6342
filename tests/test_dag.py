"""derive.dag's walks give what SymPy's give, and walk a shared subexpression once."""
import time

import sympy

from derive import dag

x, y, z, a = sympy.symbols("x y z a", real=True)


def _samples():
    shared = sympy.sin(x) * y + sympy.cos(z) ** 2
    return [
        shared * (shared + a) - sympy.exp(shared) / (1 + shared**2),
        sympy.Matrix([[shared, x + 1], [sympy.atan2(y, shared), 0]]),
        sympy.Integer(3),
        sympy.Integral(x * a, (x, 0, y)) + z,  # binds x
        sympy.Derivative(sympy.Function("f")(x, y), x) * a,
    ]


def test_free_symbols_as_sympy():
    for e in _samples():
        assert dag.free_symbols(e) == e.free_symbols, e
    assert dag.free_symbols(*_samples()) == set().union(*(e.free_symbols for e in _samples()))


def test_xreplace_as_sympy():
    rules = [{x: a}, {sympy.sin(x): z, y: 2}, {sympy.cos(z) ** 2: x}, {a: 0}, {}]
    for e in _samples():
        for rule in rules:
            got, expect = dag.xreplace(e, rule), e.xreplace(rule)
            assert got == expect and type(got) is type(expect), (e, rule)


def test_a_shared_subexpression_is_walked_once():
    """e -> sin(e) cos(e) + a forty times: a tree of 2^40 nodes, a DAG of 200.  SymPy's walks would
    not finish; these take milliseconds."""
    e = x + y
    for _ in range(40):
        e = sympy.sin(e) * sympy.cos(e) + a
    start = time.perf_counter()
    assert dag.free_symbols(e) == {x, y, a}
    r = dag.xreplace(e, {y: z})
    assert dag.free_symbols(r) == {x, z, a}
    assert time.perf_counter() - start < 5.0
