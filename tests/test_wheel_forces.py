"""§4.1 (23)-(36) through the compiled kernels: each force, deformation and point of action pushes, gives
way and lies the way the physics says, on the left wheel and on the right one.

Each side's frames have y OUTWARD (the right side's are the mirror image), so a push to the vehicle's left
is +y on the left wheel and -y on the right one: ``left = u * y``.
"""
import numpy as np
import pytest

import frontwheel

SIDES = (1.0, -1.0)
STRAIGHT = dict(alpha=0.0, sigma=0.0, psi=0.0, phi=0.0, theta_W=0.0, alpha_R=0.0)


def forces(N=0.0, C=0.0, R=0.0, S_C=0.0, u=1.0, **angles):
    a = {**STRAIGHT, **angles}
    return frontwheel.road_forces_wheel_frame(N, C, R, S_C, a["alpha"], a["sigma"], a["psi"], a["phi"],
                                              a["theta_W"], a["alpha_R"], u)


@pytest.mark.parametrize("u", SIDES)
def test_each_road_force_pushes_its_way_on_a_straight_rolling_wheel(u):
    f = forces(N=4000.0, C=1500.0, R=120.0, S_C=300.0, u=u)
    n, c, r, s = f
    np.testing.assert_allclose(n, [0, 0, 4000.0], atol=1e-12)  # N pushes the wheel up
    assert u * c[1] == pytest.approx(1500.0) and abs(c[0]) < 1e-12 and abs(c[2]) < 1e-12  # C: to the left
    assert r[0] == pytest.approx(-120.0) and abs(r[1]) < 1e-12  # R: rearward, against the travel
    assert u * s[1] == pytest.approx(300.0)  # S_C: to the left


@pytest.mark.parametrize("u", SIDES)
def test_cornering_force_is_square_to_the_travel_not_to_the_wheel(u):
    """A wheel steered 5° left (both wheels: α > 0) rolling straight on: C, to the left of the travel, has a
    forward component C sin α along the left-turned wheel's heading x_r."""
    alpha = np.radians(5.0)
    c = forces(C=1000.0, u=u, alpha=alpha)[1]
    assert c[0] == pytest.approx(1000.0 * np.sin(alpha))
    assert u * c[1] == pytest.approx(1000.0 * np.cos(alpha))


@pytest.mark.parametrize("u", SIDES)
def test_resistance_follows_the_travel_to_the_left(u):
    """Travelling 10° to the left (θ_W > 0 on both sides): R points rearward and to the right of the wheel."""
    r = forces(R=200.0, u=u, theta_W=np.radians(10.0))[2]
    assert r[0] < 0 and u * r[1] < 0
    assert np.linalg.norm(r) == pytest.approx(200.0)


@pytest.mark.parametrize("u", SIDES)
def test_forces_keep_their_magnitude_at_any_attitude(u):
    f = forces(N=3000.0, C=-800.0, R=90.0, S_C=250.0, u=u, alpha=0.3, sigma=0.05, psi=0.08, phi=-0.04,
               theta_W=0.1, alpha_R=0.25)
    np.testing.assert_allclose(np.linalg.norm(f, axis=-1), [3000.0, 800.0, 90.0, 250.0], rtol=1e-14)


def test_the_right_wheel_is_the_mirror_image_of_the_left():
    """The mirrored state (C, S_C and every left-positive angle negated, u -> -u) gives the same own-frame
    components: the right wheel in a right turn is the left wheel in a left turn."""
    left = forces(N=3000.0, C=800.0, R=90.0, S_C=250.0, u=1.0, alpha=0.3, sigma=0.05, psi=0.08, phi=-0.04,
                  theta_W=0.1, alpha_R=0.25)
    right = forces(N=3000.0, C=-800.0, R=90.0, S_C=-250.0, u=-1.0, alpha=-0.3, sigma=0.05, psi=-0.08, phi=-0.04,
                   theta_W=-0.1, alpha_R=-0.25)
    np.testing.assert_allclose(right, left, rtol=1e-14, atol=1e-11)


def deflection(N=0.0, C=0.0, R=0.0, S_C=0.0, u=1.0, k_Tu=1.5e5, k_Tv=2.5e5, **angles):
    a = {**STRAIGHT, **angles}
    return frontwheel.tyre_deflection(N, C, R, S_C, a["alpha"], a["sigma"], a["psi"], a["phi"],
                                      a["theta_W"], a["alpha_R"], k_Tu, k_Tv, u)


@pytest.mark.parametrize("u", SIDES)
def test_the_road_reaction_compresses_the_tyre(u):
    du, dv = deflection(N=5000.0, u=u)
    assert dv == pytest.approx(5000.0 / 2.5e5) and dv > 0 and abs(du) < 1e-15
    assert frontwheel.effective_radius(0.3, dv) == pytest.approx(0.3 - 0.02)  # the loaded wheel rolls smaller


@pytest.mark.parametrize("u", SIDES)
def test_a_force_to_the_left_moves_the_contact_patch_left_of_the_rim(u):
    du, dv = deflection(N=4000.0, C=1200.0, u=u)
    assert u * du == pytest.approx(1200.0 / 1.5e5)  # outward on the left wheel, inward on the right
    assert dv == pytest.approx(4000.0 / 2.5e5)


@pytest.mark.parametrize("u", SIDES)
def test_the_deformed_contact_centre_moves_along_the_wheel_axes(u):
    e = np.array([0.02, 0.2, -0.3])
    ep = frontwheel.deflected_contact_centre(e, 0.004, 0.015, 0.0, 0.0, u)
    np.testing.assert_allclose(ep - e, [0.0, 0.004, 0.015], atol=1e-15)  # Δ_u outward, Δ_v up
    # cambered 3° (top outward), steered 10°: still a move of length |(Δ_u, Δ_v)|, up for Δ_v alone
    ep = frontwheel.deflected_contact_centre(e, 0.004, 0.015, np.radians(10.0), np.radians(3.0), u)
    assert np.linalg.norm(ep - e) == pytest.approx(np.hypot(0.004, 0.015))
    up = frontwheel.deflected_contact_centre(e, 0.0, 0.015, np.radians(10.0), np.radians(3.0), u) - e
    assert up[2] == pytest.approx(0.015 * np.cos(np.radians(3.0)))


@pytest.mark.parametrize("u", SIDES)
def test_points_of_action_ahead_and_behind_the_contact_centre(u):
    ep = np.array([0.01, 0.25, -0.3])
    pts = frontwheel.force_application_points(ep, 0.01, 0.04, 0.02, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, u)
    np.testing.assert_allclose(pts, [ep + [0.01, 0, 0], ep - [0.04, 0, 0], ep - [0.02, 0, 0]], atol=1e-15)
    # travelling 10° to the left: E'' (ahead) is to the left of E', E''' (behind) to the right
    pts = frontwheel.force_application_points(ep, 0.01, 0.04, 0.02, 0.0, 0.0, 0.0, 0.0, np.radians(10.0), 0.0, u)
    assert u * (pts[0, 1] - ep[1]) > 0 and u * (pts[1, 1] - ep[1]) < 0
    np.testing.assert_allclose(np.linalg.norm(pts - ep, axis=-1), [0.01, 0.04, 0.02], rtol=1e-14)


def spindle(u=1.0, W_W=200.0, g=9.81, a=(0.0, 0.0, 9.81), V_F=0.0, rho=100.0, N=0.0, C=0.0, R=0.0, S_C=0.0,
            **angles):
    s = {**STRAIGHT, **angles}
    return frontwheel.spindle_force(W_W, g, *a, V_F, rho, N, C, R, S_C, s["alpha"], s["sigma"], s["psi"], s["phi"],
                                    s["theta_W"], s["alpha_R"], u)


@pytest.mark.parametrize("u", SIDES)
def test_a_wheel_at_rest_is_pressed_down_by_the_spindle(u):
    x, y, z = spindle(u=u, N=4000.0)
    assert z == pytest.approx(200.0 - 4000.0) and z < 0 and abs(x) < 1e-12 and abs(y) < 1e-12


@pytest.mark.parametrize("u", SIDES)
def test_a_turn_needs_a_spindle_force_towards_its_centre(u):
    """No road side force: in a left turn (ρ > 0) the spindle pulls the wheel to the left, in a right turn
    (ρ < 0) to the right, on both wheels, by the centripetal (W_W/g) V_F²/ρ."""
    need = 200.0 / 9.81 * 20.0**2 / 80.0
    left_turn = spindle(u=u, V_F=20.0, rho=80.0, N=4000.0)
    right_turn = spindle(u=u, V_F=20.0, rho=-80.0, N=4000.0)
    assert u * left_turn[1] == pytest.approx(need) and u * right_turn[1] == pytest.approx(-need)
    # with the cornering force supplying it all, the spindle has nothing to add sideways
    assert abs(spindle(u=u, V_F=20.0, rho=80.0, N=4000.0, C=need)[1]) < 1e-9


@pytest.mark.parametrize("u", SIDES)
def test_rolling_resistance_is_balanced_by_a_forward_spindle_force(u):
    x, _, _ = spindle(u=u, N=4000.0, R=150.0)
    assert x == pytest.approx(150.0)  # the spindle pushes the wheel forward against R
