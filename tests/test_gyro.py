"""§4.2, the gyroscopic moments (41)-(48): physical signs on both wheels, the limit of (42), the reconstruction.

A moment's kernel value is its physical component along the paper's axis (η forward for M_α, η' down
for M_ψ); its direction kernel gives that axis in the side's own wheel frame.  To see where it points
in the vehicle (x forward, y to the LEFT, z up), the direction is carried through (4) into the side's
own xyz and mirrored by diag(1, u, 1).
"""
import numpy as np
import pytest

import frontwheel as fw

J_W, J_W_P, EPS = 0.779, 0.256, np.radians(80.0)  # the Sedan's wheel; the spindle 80° from the kingpin
LAM, THETA_K = np.radians(8.0), np.radians(3.0)


def _vehicle(direction, alpha, sigma, u):
    """A wheel-frame direction (own axes) in the vehicle's right-handed axes."""
    m = fw.wheel_frame(alpha, sigma, u)
    return np.diag([1.0, u, 1.0]) @ (m.T @ direction)


def _consistent(alpha_K, u):
    """The steer α and camber σ that the kingpin rotation α_K gives (the spindle is y_r)."""
    s = fw.kingpin_frame(LAM, THETA_K).T @ fw.spindle_direction_kingpin(EPS, alpha_K, u)
    return np.arctan2(-u * s[0], s[1]), np.arctan2(-s[2], np.hypot(s[0], s[1]))


@pytest.mark.parametrize("u", [1.0, -1.0])
def test_a_wheel_rolling_forward_steered_left_is_tipped_top_to_the_right(u):
    """H points to the vehicle's left (both wheels roll forward); steering left turns it rearward at the
    rate α̇_K J_W ω, so the wheel's inertia pushes back: a moment forward, about +x, which rolls the
    wheel's top to the vehicle's right (the left wheel's camber decreases, the right wheel's grows)."""
    omega, rate, alpha_K = 60.0, 1.0, 0.1
    m = fw.steer_gyro_moment(J_W, J_W_P, omega, rate, EPS, u)
    assert m > 0 and m == pytest.approx(J_W * omega * rate * np.sin(EPS), rel=0.02)
    alpha, sigma = _consistent(alpha_K, u)
    d = fw.steer_gyro_direction(alpha, sigma, LAM, THETA_K, alpha_K, u)
    assert abs(d[1]) < 1e-12 and np.linalg.norm(d) == pytest.approx(1.0)
    moment = m * _vehicle(d, alpha, sigma, u)
    assert moment[0] > 0.9 * m  # forward
    top = _vehicle(np.array([0.0, 0.0, 1.0]), alpha, sigma, u)  # the wheel's top, from its centre
    assert np.cross(moment, top)[1] < 0  # the top is pushed to the vehicle's right
    # and steering right turns all of it round
    assert fw.steer_gyro_moment(J_W, J_W_P, omega, -rate, EPS, u) < 0


@pytest.mark.parametrize("u", [1.0, -1.0])
def test_a_body_rolling_to_the_right_steers_both_wheels_to_the_right(u):
    """Roll ψ̇ > 0 (body to the right) turns H (to the left) upward; the reaction is a moment downward,
    about -z: it steers the wheel to the right, on both sides."""
    omega, rate, alpha_K = 60.0, 0.5, 0.0
    m = fw.roll_gyro_moment(J_W, J_W_P, omega, rate, THETA_K, EPS, alpha_K, u)
    assert m > 0
    alpha, sigma = _consistent(alpha_K, u)
    d = fw.roll_gyro_direction(alpha, sigma, LAM, THETA_K, EPS, alpha_K, u)
    assert abs(d[1]) < 1e-12
    moment = m * _vehicle(d, alpha, sigma, u)
    assert moment[2] < -0.9 * m  # about -z: clockwise seen from above, a turn to the right
    assert moment[2] == pytest.approx(-J_W * omega * rate, rel=0.05)


@pytest.mark.parametrize("u", [1.0, -1.0])
def test_42_tends_to_J_W_omega_rate_sin_eps_as_the_rate_over_omega_vanishes(u):
    omega = 100.0
    for ratio in (1e-2, 1e-4, 1e-6):
        rate = ratio * omega
        m = fw.steer_gyro_moment(J_W, J_W_P, omega, rate, EPS, u)
        assert m / (J_W * omega * rate * np.sin(EPS)) == pytest.approx(1.0, abs=2 * ratio)
    # the second term is not nothing: at α̇_K = ω / 2 it shows, with the sign u gives it
    m = fw.steer_gyro_moment(J_W, J_W_P, omega, omega / 2, EPS, u)
    assert abs(m / (J_W * omega * omega / 2 * np.sin(EPS)) - 1) > 1e-3


def test_mu_of_43_vanishes_only_where_the_wheel_frame_has_the_spindle():
    alpha, sigma = _consistent(0.3, 1.0)
    assert abs(fw.steer_gyro_direction(alpha, sigma, LAM, THETA_K, 0.3, 1.0)[1]) < 1e-12
    assert abs(fw.steer_gyro_direction(alpha, sigma + 0.05, LAM, THETA_K, 0.3, 1.0)[1]) > 1e-3


def test_45_and_46_are_lost_and_the_reconstruction_is_the_projects(audit_records):
    """What (45), (46) were is undetermined: the verdict is lost, and both hold the one reconstruction of the gap
    (the components and the magnitude), assigned to neither; it is compared with the derivation and tied by
    cross-checks to the printed (44), (47)."""
    by = {r["number"]: r for r in audit_records}
    assert by[45]["reconstructed_latex"] == by[46]["reconstructed_latex"]
    assert set(by[45]["reconstructed_latex"]) == {"psi_dot_xi_p", "psi_dot_zeta_p", "H_psi_xi_p", "H_psi_zeta_p",
                                                  "value"}
    for n in (45, 46):
        r = by[n]
        assert r["verdict"] == "lost" and r["lost"] and r["assumed"] and r["reconstructed_latex"]
        assert "undetermined" in r["note"] and "not the paper's" in r["note"] and "assigned to neither" in r["note"]
        assert any("ピンドル長" in b["verbatim"] for b in r["blocks"])
        printed = [e for e in r["evidence"] if e["check"].startswith(f"({n}) printed")]
        assert printed and all(e["result"] == "pass" for e in printed) and {e["u"] for e in printed} == {1, -1}
        rebuilt = [e for e in r["evidence"] if e["check"].startswith(f"({n}) reconstructed")]
        assert {e["check"].split()[2] for e in rebuilt} == set(r["reconstructed_latex"])


def test_roll_gyro_moments_docstring_keeps_the_print_and_the_reconstruction_apart():
    """The kernel's docstring says that (45), (46) are lost and undetermined and that it computes the project's
    reconstruction; its verdicts are lost, never 'reconstructed'."""
    doc = " ".join(fw.roll_gyro_moment.__doc__.split())
    assert "equation (44), (45), (46); audit verdict: verified-after-ocr-fix, lost, lost." in doc
    assert "(45), (46) are lost (what they were is undetermined): this is the project's reconstruction" in doc


def test_a_wrong_reconstruction_is_undetermined():
    """The reconstructed magnitude with the sign of its second term flipped: the audit must not call it lost
    (the reconstruction matched), but undetermined."""
    from dataclasses import replace

    from derive.audit import audit_lost
    from derive.symbols import canonical_names
    from derive.equations import derivations
    from derive.paper import all_lost

    rec = next(r for r in all_lost() if r.number == 46)
    bad = replace(rec, forms=tuple((k, v.replace("J_W \\omega + u(l, r)", "J_W \\omega - u(l, r)") if k == "value" else v)
                                   for k, v in rec.forms))
    assert bad.forms != rec.forms
    entry = audit_lost(bad, derivations()[46], canonical_names(), {})
    assert entry["verdict"] == "undetermined"


def test_the_right_handed_check_catches_a_missing_minus_u():
    """Drop -u from (41)'s law in the model: the vehicle-frame check of (42) fails on the right wheel only."""
    import sympy

    from derive.checks import gyro as gyro_checks
    from derive.equations import derivations
    from derive.model import gyro
    from derive.model.sides import u

    d = derivations()[42]
    wrong = replace_value(d, d.forms["value"].subs(u, 1))
    ev = gyro_checks.steer_moment_is_minus_the_rate_of_change_of_the_wheels_angular_momentum(wrong, derivations(), {})
    assert {e["u"]: e["result"] for e in ev} == {1: "pass", -1: "fail"}
    assert sympy.simplify(gyro.steer_gyro_moment().subs(u, 1) - gyro.steer_gyro_moment().subs(u, -1)) != 0


def replace_value(d, value):
    from dataclasses import replace

    return replace(d, forms={**d.forms, "value": value})
