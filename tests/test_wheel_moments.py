"""The wheel's rotation (37)-(40) through the compiled kernels: each sign tested physically on both wheels.

Physical sense (derive/model/motion.py): φ̈*_i, φ*_i and u M_W are right-hand rotations / moments about the
wheel's own axes as vectors in space (x_r forward, y_r outward, z_r up), so for the right wheel, whose y_r
points to the right, a left-positive physical rotation about the forward axis reads with the opposite sign."""
import numpy as np
import pytest

import frontwheel as fw
from derive.kernels import SPECS

SPEC = {s.name: s for s in SPECS}
QUIET = dict(N=4000.0, C_force=0.0, R_force=0.0, S_C=0.0, alpha=0.0, sigma=0.0, psi=0.0, phi=0.0, theta_W=0.0,
             alpha_R=0.0, d_2=0.0, d_3=0.0, d_star=0.0, Delta_u=0.0, r_e=0.3, J_W=1.0, J_W_p=0.6, M_a=0.0,
             lambda_Ma_r=0.0, mu_Ma_r=0.0, nu_Ma_r=0.0, M_psi=0.0, lambda_Mpsi_r=0.0, mu_Mpsi_r=0.0, nu_Mpsi_r=0.0,
             phi_star_x_dd=0.0, phi_star_z_dd=0.0, theta=0.0)


def call(name, u, **state):
    values = {**QUIET, **state, "u": float(u)}
    return getattr(fw, name)(*[np.float64(values[n]) for n in SPEC[name].inputs])


@pytest.mark.parametrize("u", [1, -1])
def test_rearward_force_at_the_contact_spins_the_wheel_up(u):
    """R pulls the contact patch, below K, backwards: that turns a forward-rolling wheel faster (the road drives
    a free wheel); ω̇ = u φ̈*_y = R r_e / J_W on both wheels."""
    acc = call("wheel_spin_acceleration", u, N=0.0, R_force=200.0)
    assert u * acc == pytest.approx(200.0 * 0.3 / 1.0)


@pytest.mark.parametrize("u", [1, -1])
def test_road_reaction_ahead_of_the_contact_retards_the_spin(u):
    """N acts d'' ahead of the contact centre: it brakes the rolling (ω̇ < 0); at R r_e = N d'' a free wheel rolls
    steadily."""
    assert u * call("wheel_spin_acceleration", u, d_2=0.01) == pytest.approx(-4000.0 * 0.01)
    assert call("wheel_spin_acceleration", u, d_2=0.01, R_force=4000.0 * 0.01 / 0.3) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("u", [1, -1])
def test_cornering_force_through_the_contact_centre_does_not_spin_the_wheel(u):
    assert call("wheel_spin_acceleration", u, C_force=3000.0) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("u", [1, -1])
def test_spindle_holds_the_wheel_against_a_leftward_push_at_the_contact(u):
    """A leftward C at the contact, r_e below K, tips the wheel's top to the right: +r_e C about the forward axis
    (right-hand rule).  With no angular acceleration the spindle holds it: its physical moment u M_Wx = -r_e C."""
    m_x, m_z = call("spindle_moments", u, C_force=3000.0)
    assert u * m_x == pytest.approx(-0.3 * 3000.0)
    assert m_z == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("u", [1, -1])
def test_drag_outboard_of_the_centre_turns_the_wheel_outward(u):
    """R at a contact displaced outward by Δ_u: drag on the outer side turns the wheel towards that side, left for
    the left wheel (+ about up), right for the right one; the spindle's physical moment u M_Wz holds it."""
    _, m_z = call("spindle_moments", u, N=0.0, R_force=300.0, Delta_u=0.01)
    assert u * m_z == pytest.approx(-u * 0.01 * 300.0)


@pytest.mark.parametrize("u", [1, -1])
def test_spindle_moment_provides_the_angular_acceleration(u):
    """No road moment: the spindle alone turns the wheel, u M_W = J'_W φ̈*."""
    m_x, m_z = call("spindle_moments", u, N=0.0, phi_star_x_dd=2.0, phi_star_z_dd=-3.0)
    assert (u * m_x, u * m_z) == (pytest.approx(0.6 * 2.0), pytest.approx(0.6 * -3.0))


@pytest.mark.parametrize("u", [1, -1])
def test_gyro_moment_enters_without_u(u):
    """M_α is a physical-sense magnitude along its own-frame direction: it adds M_α λ to the physical moment."""
    m_x, _ = call("spindle_moments", u, N=0.0, M_a=50.0, lambda_Ma_r=1.0)
    assert u * m_x == pytest.approx(-50.0)


def test_mirror_images_give_even_spindle_moments():
    """The mirror state (odd inputs negated, u -> -u): the own-coordinate moments are the same."""
    state = dict(C_force=2500.0, S_C=400.0, R_force=150.0, alpha=0.2, sigma=0.05, psi=0.04, phi=0.03, theta_W=0.1,
                 alpha_R=0.15, d_2=0.01, d_3=0.03, d_star=0.02, Delta_u=0.005, M_a=30.0, lambda_Ma_r=0.9, nu_Ma_r=0.2,
                 M_psi=10.0, lambda_Mpsi_r=0.1, nu_Mpsi_r=0.95, phi_star_x_dd=3.0, phi_star_z_dd=-2.0)
    odd = {"C_force", "S_C", "alpha", "psi", "theta_W", "alpha_R", "M_a", "M_psi", "phi_star_x_dd", "phi_star_z_dd"}
    mirrored = {k: (-v if k in odd else v) for k, v in state.items()}
    np.testing.assert_allclose(call("spindle_moments", 1, **state), call("spindle_moments", -1, **mirrored), rtol=1e-12)
    assert call("wheel_spin_acceleration", 1, **state) == pytest.approx(-call("wheel_spin_acceleration", -1, **mirrored))


@pytest.mark.parametrize("u", [1, -1])
def test_camber_angle_of_a_wheel_leaning_outward(u):
    """Top outward by σ on a level body: the left wheel leans left, a negative rotation about the forward axis; the
    right wheel leans right, a positive one: φ*_x = -u σ."""
    x, z = call("wheel_rotation_angles", u, sigma=0.05)
    assert x == pytest.approx(-u * 0.05)
    assert z == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("u", [1, -1])
def test_heading_angle_of_a_wheel_steered_left(u):
    """Steer left (α > 0) on a body yawed left (θ > 0): both wheels turn anticlockwise seen from above, φ*_z = α + θ;
    with camber it is tan⁻¹{tan(α + θ)/cos σ} (the print's (40), no roll or pitch)."""
    assert call("wheel_rotation_angles", u, alpha=0.2, theta=0.3)[1] == pytest.approx(0.5)
    got = call("wheel_rotation_angles", u, alpha=0.2, theta=0.3, sigma=0.1)[1]
    assert got == pytest.approx(np.arctan(np.tan(0.5) / np.cos(0.1)))


def test_40_records_that_the_heading_rate_is_the_turn_about_z_r_to_first_order_only(audit_records):
    """d/dt of the printed φ*_z against ω·z_r = ḣ cos σ: the closed form of the excess holds, it vanishes at σ = 0,
    and its size with the camber constant is measured (a few per cent at the domain's camber), not zero."""
    r = next(r for r in audit_records if r["number"] == 40)
    ev = [e for e in r["evidence"] if e.get("cross_check") == "heading_rate_is_the_rate_of_turn_about_z_r_to_first_order_only"]
    assert {e["result"] for e in ev if "camber constant" not in e["check"]} == {"pass"}
    size = [e for e in ev if "camber constant" in e["check"]]
    assert {e["u"] for e in size} == {1, -1} and all(e["result"] == "measured" for e in size)
    assert 0.01 < max(float(e["max_abs_diff"]) for e in size) < 0.1
    assert "σ σ̇ sin h cos h + ḣ σ² cos²h + O(σ³)" in r["note"]


def test_37_to_39_are_shown_term_by_term(audit_records):
    """Each road force's printed term of (37)-(39) is split into arm × direction products, each factor matched with
    the derived component it stands for (printed = ±1 or ±u times it, compared at 200 points on both sides), each
    product's sign the derived moment's; and the upright, straight moments are the physical ones: N's about x_r is
    u N Δ_u (N up at Δ_u outward), its about y_r -u N d'' (ahead of the contact, it retards the spin), C's about z_r
    -C d''' (behind the centre, it turns the wheel to the right, as the trail does), R has none about x_r."""
    by = {r["number"]: r for r in audit_records}
    upright = {}
    for n in (37, 38, 39):
        t = by[n]["terms"]
        assert t["kind"] == "products" and [r["form"] for r in t["rows"]] == ["N", "C", "R", "S_C"]
        for row in t["rows"]:
            assert len(row["products"]) == 2, (n, row["form"])
            for p in row["products"]:
                assert p["sign_agrees"] and "?" not in (p["arm_relation"], p["direction_relation"]), (n, row["form"], p)
                assert all(c["result"] == "pass" and c["points"] >= 200 and c["sides"] == [1, -1] for c in p["checks"])
            upright[n, row["form"]] = row["upright"]
        summary = [e for e in by[n]["evidence"] if "term by term" in e["check"]]
        assert len(summary) == 1 and summary[0]["result"] == "pass"
    assert upright[37, "N"] == r"\Delta_u N u(l, r)" and upright[37, "R"] == "0"
    assert upright[38, "N"] == r"- N d'' u(l, r)" and upright[39, "C"] == r"- C d'''"


def test_a_wrong_sign_in_a_printed_product_shows_in_the_term_table():
    """(37)'s N term with the sign of its second product flipped: the table marks that product's sign as not the
    derived moment's, and its summary check fails."""
    from derive.audit import _parse_record, latex_of
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import all_records
    from derive.terms import term_table

    rec, d, names = next(r for r in all_records() if r.number == 37), derivations()[37], canonical_names()
    latex, parsed = _parse_record(rec, d, names)
    flipped = latex["N"].replace(r"\quad + \left(\Delta_u", r"\quad - \left(\Delta_u", 1)
    assert flipped != latex["N"]
    table, summary = term_table(37, d.terms, {**latex, "N": flipped}, names, parsed, d.domains, latex_of)
    n = next(r for r in table["rows"] if r["form"] == "N")
    assert [p["sign_agrees"] for p in n["products"]] == [True, False] and n["products"][1]["arm_relation"] == "-r_y"
    assert summary["result"] == "fail"
    _, good = term_table(37, d.terms, latex, names, parsed, d.domains, latex_of)
    assert good["result"] == "pass"


def test_the_moment_equations_report_their_terms_instead_of_the_long_expansions(audit_records):
    """(37)-(39), (49)-(54): the term table in AUDIT.md, and the forms it covers not printed whole there (they stay in
    audit.json); the forms it does not cover ((37)-(39)'s left side and spindle and gyroscopic moments) are."""
    from derive.emit import GENERATED

    text = (GENERATED / "AUDIT.md").read_text(encoding="utf-8")
    by = {r["number"]: r for r in audit_records}
    for n in (37, 38, 39, 49, 50, 51, 52, 53, 54):
        section = text.split(f"\n## ({n}) ")[1].split("\n## (")[0]
        assert "| force | at |" in section.split("Term by term", 1)[1] and "The derived arms and directions" in section
        covered = by[n]["terms"]["forms"]
        assert covered == (["N", "C", "R", "S_C"] if n < 40 else ["lhs"])
        for form in by[n]["derived_latex"]:
            assert (f"Derived ({form}):" in section) == (form not in covered), (n, form)
            assert form in by[n]["printed_latex"] or n == 37 and form == "inertia"
