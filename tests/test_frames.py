"""The frames (1)-(7) of the model: signs, conventions, the mirror rule, and (5) from Fig. 4."""
import math

import pytest
import sympy

from derive.checks import mirror, odd_symbols, registered, run_check
from derive.compare import passed
from derive.equations import derivations
from derive.model import frames
from derive.model.sides import reduce_side, u
from derive.symbols import sym

x = sympy.Symbol("x", real=True)


@pytest.mark.parametrize("side", [1, -1])
def test_side_rules_are_identities_at_both_sides(side):
    for e in [sympy.sin(u * x), sympy.cos(u * x), sympy.sin(-2 * u * x), u**2, u**3 * sympy.cos(x)]:
        assert sympy.simplify(reduce_side(e).subs(u, side) - e.subs(u, side)) == 0


def num(m, **vals):
    subs = {sym(k): v for k, v in vals.items()}
    return [[float(m[i, j].subs(subs)) for j in range(3)] for i in range(3)]


@pytest.mark.parametrize("side", [1, -1])
def test_positive_camber_tilts_the_wheel_top_outward(side):
    # z_r (third row of m_r) in body coordinates: y is outward on both sides.
    m = num(frames.wheel_frame(), alpha=0.0, sigma=0.1, u=side)
    assert m[2][1] > 0


def test_positive_steer_turns_both_wheels_left():
    # x_r (first row) in body coordinates; body y is outward: left for u=+1, right for u=-1.
    left = num(frames.wheel_frame(), alpha=0.1, sigma=0.0, u=1)
    right = num(frames.wheel_frame(), alpha=0.1, sigma=0.0, u=-1)
    assert left[0][1] > 0  # heading gains +y_left: to the left
    assert right[0][1] < 0  # heading gains -y_right: to the left


def test_roll_tilts_the_road_normal_the_same_way_in_the_vehicle():
    # Road normal z_R in each side's body frame; a body-common roll must tilt it towards
    # the same vehicle side: +y on the left frame is -y on the right frame.
    left = num(frames.road_frame(), psi=0.05, phi=0.0, u=1)
    right = num(frames.road_frame(), psi=0.05, phi=0.0, u=-1)
    assert left[2][1] == pytest.approx(-right[2][1]) and left[2][1] != 0


def test_pitch_is_the_same_on_both_sides():
    assert num(frames.road_frame(), psi=0.0, phi=0.07, u=1) == num(frames.road_frame(), psi=0.0, phi=0.07, u=-1)


def test_kingpin_axis_leans_back_and_in_for_positive_caster_and_inclination():
    k = frames.kingpin_axis().subs({frames.theta_K: 0.1, frames.lam: 0.15})
    assert float(k[0]) < 0 and float(k[1]) < 0 and float(k[2]) > 0


def test_parity_of_the_frame_angles():
    odd = {s.name for s in odd_symbols()}
    assert {"alpha", "psi"} <= odd
    assert not odd & {"phi", "sigma", "lam", "gamma", "theta_K", "theta_L", "phi_L", "theta_oa",
                      "theta_U", "phi_U", "theta_bc"}


@pytest.mark.parametrize("number", [1, 2, 3, 4, 6, 7])
def test_mirror_rule_symbolically(number):
    m = derivations()[number].forms["expanded"]
    d = (mirror(m) - m).applyfunc(lambda e: sympy.expand(reduce_side(e)))
    assert d == sympy.zeros(3, 3)


def test_mirror_rule_detects_a_wrong_parity(monkeypatch):
    # With pitch wrongly declared odd in the symbol table, the rule must fail for the road frame.
    import derive.checks as checks

    wrong = checks.odd_symbols() | {frames.phi}
    monkeypatch.setattr(checks, "odd_symbols", lambda: wrong)
    m = frames.road_frame()
    d = (checks.mirror(m) - m).applyfunc(lambda e: sympy.expand(reduce_side(e)))
    assert d != sympy.zeros(3, 3)
    from derive.checks.frames import frame_checks

    ev = frame_checks(1, m)
    assert any(e["result"] == "fail" and "mirror" in e["check"] for e in ev)


@pytest.fixture(scope="module")
def printed_forms():
    from derive.symbols import canonical_names
    from derive.paper import all_records
    from derive.paper.latex import parse

    return {r.number: {k: parse(v, canonical_names()) for k, v in r.form_latex().items()} for r in all_records()}


@pytest.mark.parametrize("check", registered(), ids=lambda c: c.name)
def test_cross_check_passes(check, audit_records):
    """Each registered cross-check, on its own, as the audit ran it (the session's one derive run; a failure
    names the check and gives the counterexample)."""
    targets = {d.number for d in derivations().values() if check.applies(d)}
    assert targets, f"{check.name} applies to no equation"
    for r in audit_records:
        if r["number"] not in targets:
            continue
        ev = [e for e in r["evidence"] if e.get("cross_check") == check.name]
        assert ev, f"({r['number']}): the audit has no evidence of {check.name}"
        assert passed(ev), [(e["check"], e["u"], e.get("counterexample")) for e in ev if e["result"] != "pass"]


def test_every_equation_has_a_cross_check():
    derived = derivations()
    for n, d in derived.items():
        assert any(c.applies(d) for c in registered()), f"({n}) has no cross-check"


def test_a_failing_cross_check_names_itself_with_a_counterexample(printed_forms):
    """A check registered to (4) that claims a false property fails with its own name."""
    import derive.checks as checks
    from derive.compare import compare

    def camber_is_zero(d, derived, printed):
        return compare("(4) σ does not enter (4)", d.forms["expanded"], frames.wheel_frame(sigma=0),
                       d.forms["expanded"].free_symbols - {u}, seed=4)

    check = checks.CrossCheck("camber_is_zero", (4,), None, camber_is_zero)
    ev = run_check(check, derivations()[4], derivations(), printed_forms)
    bad = [e for e in ev if e["result"] == "fail"]
    assert bad and all(e["cross_check"] == "camber_is_zero" and "counterexample" in e for e in bad)


def test_cross_check_registration_is_refused_twice_or_without_target():
    import derive.checks as checks

    registered()

    def frame_is_a_rotation_obeying_the_mirror_rule(d, derived, printed):
        return []

    with pytest.raises(ValueError, match="two cross-checks"):
        checks.cross_check(4)(frame_is_a_rotation_obeying_the_mirror_rule)
    with pytest.raises(ValueError, match="numbers or when"):
        checks.cross_check()


def test_theta_K_numbers():
    # tan θ_K = tan γ cos λ at a hand-checked point.
    g, l = math.radians(5.0), math.radians(9.0)
    tk = float(frames.kingpin_theta_K().subs({frames.gamma: g, frames.lam: l}))
    assert math.tan(tk) == pytest.approx(math.tan(g) * math.cos(l), rel=1e-15)
