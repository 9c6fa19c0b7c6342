"""§4.5 (63)-(67) through the compiled kernels: each law pushes the way the physics says, on the left wheel
and on the right one, and the roll angle comes back from a body rolled by a known angle.

Each side's frames have y OUTWARD (the right side's are the mirror image): a push to the vehicle's left is
+y on the left wheel and -y on the right one.  C and S_C are left positive on both wheels (odd).
"""
import numpy as np
import pytest

import frontwheel

SIDES = (1.0, -1.0)


def road_forces(C=0.0, R=0.0, S_C=0.0, u=1.0, alpha=0.0, sigma=0.0, theta_W=0.0, alpha_R=0.0):
    return frontwheel.road_forces_wheel_frame(0.0, C, R, S_C, alpha, sigma, 0.0, 0.0, theta_W, alpha_R, u)


@pytest.mark.parametrize("u", SIDES)
def test_a_wheel_pointing_left_of_its_travel_is_pushed_left_on_either_side(u):
    """The wheel heads 3° left of its travel (β_F > 0 on both wheels): C > 0, to the vehicle's left (+y on
    the left wheel, -y on the right); 3° right: to the right."""
    for beta, sense in ((np.radians(3.0), 1.0), (-np.radians(3.0), -1.0)):
        c = frontwheel.cornering_force(60000.0, beta)
        assert np.sign(c) == sense
        f = road_forces(C=c, u=u, alpha_R=beta)[1]  # travel straight ahead, the wheel heading β_F
        assert np.sign(u * f[1]) == sense


def test_cornering_force_is_linear_and_odd():
    beta = np.linspace(-0.2, 0.2, 9)
    c = frontwheel.cornering_force(50000.0, beta)
    np.testing.assert_allclose(c, 50000.0 * beta, rtol=1e-15)
    np.testing.assert_allclose(frontwheel.cornering_force(50000.0, -beta), -c, rtol=1e-15)


@pytest.mark.parametrize("u", SIDES)
def test_road_resistance_retards_the_wheel_for_a_slip_either_way(u):
    """R ≥ 0, the same for a slip to the left and to the right (an odd and a non-integer n included), and
    (25) turns it against the travel."""
    for n in (1.0, 1.5, 2.0, 3.0):
        left = frontwheel.road_resistance(0.015, 20.0, n, 0.1, 4000.0)
        right = frontwheel.road_resistance(0.015, 20.0, n, -0.1, 4000.0)
        assert left == pytest.approx(0.015 * (1 + 20.0 * 0.1**n) * 4000.0, rel=1e-14)
        assert right == pytest.approx(left, rel=1e-15) and left > 0.015 * 4000.0
        f = road_forces(R=right, u=u, theta_W=0.2)[2]
        travel = np.array([np.cos(0.2), u * np.sin(0.2), 0.0])  # θ_W left positive, own road axes
        assert f @ travel == pytest.approx(-right)
    assert frontwheel.road_resistance(0.015, 20.0, 2.0, 0.0, 4000.0) == pytest.approx(60.0)


def test_the_printed_power_of_a_negative_slip_is_not_a_resistance():
    """Why the kernel reads |β_F|^n: β_F^n as printed, for a right slip, is not real (n = 1.5) or makes the
    resistance smaller than with no slip (n = 1)."""
    with np.errstate(invalid="ignore"):
        assert np.isnan(np.power(-0.1, 1.5))
    assert 0.015 * (1 + 20.0 * (-0.1)**1) * 4000.0 < 0.015 * 4000.0
    assert frontwheel.road_resistance(0.015, 20.0, 1.0, -0.1, 4000.0) > 0.015 * 4000.0


@pytest.mark.parametrize("u", SIDES)
def test_camber_thrust_points_where_the_top_leans(u):
    """σ = 5° top outward, no roll or pitch: the left wheel's top leans left, the right wheel's right; the
    thrust of (65), turned by (26) into the wheel frame, has a positive z_r (up the wheel) component, and
    points outward (to the left on the left wheel, the right on the right: +y in each own frame)."""
    sigma = np.radians(5.0)
    sigma_R = frontwheel.ground_camber(0.0, sigma, 0.0, 0.0, u)
    assert sigma_R == pytest.approx(sigma)
    s = frontwheel.camber_thrust(4000.0, sigma_R, u)
    assert np.sign(s) == u  # + to the vehicle's left on the left wheel, - (right) on the right one
    f = road_forces(S_C=s, u=u, sigma=sigma)[3]  # wheel frame: the road's y_R, z_R seen from the tilted wheel
    assert f[2] > 0  # along z_r, the wheel's up axis: the side the top leans to
    # in its own road axes the thrust is outward (+y_R: y_R component u S_C) and of size C_C σ_R
    assert u * s > 0 and abs(s) == pytest.approx(4000.0 * sigma)


@pytest.mark.parametrize("u", SIDES)
def test_camber_thrust_at_any_attitude_pushes_up_the_wheel_plane(u):
    rng = np.random.default_rng(65)
    a, s, ps, ph = (rng.uniform(lo, hi, 200) for lo, hi in ((-0.7, 0.7), (-0.2, 0.2), (-0.15, 0.15), (-0.1, 0.1)))
    sigma_R = frontwheel.ground_camber(a, s, ps, ph, u)
    alpha_R = frontwheel.ground_steer_angle(a, s, ps, ph, u)
    thrust = frontwheel.camber_thrust(3000.0, sigma_R, u)
    f = frontwheel.road_forces_wheel_frame(0.0, 0.0, 0.0, thrust, a, s, ps, ph, 0.0, alpha_R, u)[..., 3, :]
    assert np.all(f[..., 2] > 0)


def test_spring_force_is_a_push_in_compression_and_the_damper_resists_the_motion():
    assert frontwheel.spring_force(50000.0, 0.02, 3000.0, 0.0) == pytest.approx(1000.0)  # compressed: push
    assert frontwheel.spring_force(50000.0, -0.01, 3000.0, 0.0) == pytest.approx(-500.0)  # extended: pull
    assert frontwheel.spring_force(50000.0, 0.0, 3000.0, 0.5) == pytest.approx(1500.0)  # compressing: resists
    assert frontwheel.spring_force(50000.0, 0.0, 3000.0, -0.5) == pytest.approx(-1500.0)


def test_spring_force_pushes_the_seat_away_from_the_upper_end():
    """A spring 2 cm shorter than its free length: -∂U/∂P by finite differences (U = k δ²/2) is F_S along Q → P."""
    p, q, l0, k = np.array([0.0, 0.2, 0.0]), np.array([0.02, 0.1, 0.35]), 0.0, 40000.0
    l = np.linalg.norm(q - p)
    l0 = l + 0.02
    f_s = frontwheel.spring_force(k, frontwheel.spring_deflection(l0, l), 0.0, 0.0)
    assert f_s == pytest.approx(k * 0.02)

    def energy(pp):
        return 0.5 * k * (l0 - np.linalg.norm(q - pp))**2

    h = 1e-7
    grad = np.array([(energy(p + h * e) - energy(p - h * e)) / (2 * h) for e in np.eye(3)])
    direction = frontwheel.spring_direction(p, q)  # P → Q
    np.testing.assert_allclose(-grad, -f_s * direction, rtol=1e-6)


def _rolled_contacts(psi0, h=0.3, c=0.6, y_l=0.15, y_r=0.2):
    """Contact centres of a body rolled by ψ0 about its forward axis (left side up), each in its own side's
    frame, the road h below the origins' midpoint (vehicle axes x forward, y left, z up)."""
    z_l = (-h - np.sin(psi0) * (c + y_l)) / np.cos(psi0)
    z_r = (-h + np.sin(psi0) * (c + y_r)) / np.cos(psi0)
    return dict(x_e_p_left=0.0, y_e_p_left=y_l, z_e_p_left=z_l, x_e_p_right=0.0, y_e_p_right=y_r, z_e_p_right=z_r,
                c=c)


@pytest.mark.parametrize("psi0", (-0.12, -0.03, 0.0, 0.05, 0.12))
def test_roll_angle_of_a_body_rolled_by_a_known_angle(psi0):
    k = _rolled_contacts(psi0)
    left = (k["x_e_p_left"], k["y_e_p_left"], k["z_e_p_left"])
    right = (k["x_e_p_right"], k["y_e_p_right"], k["z_e_p_right"])
    # from the left side (this E' the left one, u = +1) and from the right side (u = -1): one ψ
    assert frontwheel.body_roll_angle(*left, *right, k["c"], 0.0, 1.0) == pytest.approx(psi0, abs=1e-15)
    assert frontwheel.body_roll_angle(*right, *left, k["c"], 0.0, -1.0) == pytest.approx(psi0, abs=1e-15)
    if psi0 > 0:
        assert k["z_e_p_left"] < k["z_e_p_right"]  # left side up: the left contact is further below its O
    printed = (k["z_e_p_right"] - k["z_e_p_left"]) / (k["y_e_p_right"] + k["y_e_p_left"] + 2 * k["c"])
    assert np.arctan(printed) == pytest.approx(psi0, abs=1e-15)  # pitch 0: the print is exact


def test_roll_angle_agrees_with_the_road_frame_of_either_side():
    """At roll ψ, pitch φ from the kernel, both contact centres lie at one height z_R, each through its own
    side's road frame (1); the printed (67) (φ = 0) is off by the pitch term when the contacts are not abreast."""
    rng = np.random.default_rng(67)
    n = 500
    xl, xr = rng.uniform(-0.2, 0.2, (2, n))
    yl, yr = rng.uniform(0.05, 0.35, (2, n))
    zl, zr = rng.uniform(-0.5, -0.15, (2, n))
    c, phi = rng.uniform(0.3, 0.9, n), rng.uniform(-0.1, 0.1, n)
    psi = frontwheel.body_roll_angle(xl, yl, zl, xr, yr, zr, c, phi, 1.0)
    np.testing.assert_allclose(frontwheel.body_roll_angle(xr, yr, zr, xl, yl, zl, c, phi, -1.0), psi, atol=1e-15)
    heights = []
    for u, p in ((1.0, np.stack([xl, yl + c, zl], -1)), (-1.0, np.stack([xr, yr + c, zr], -1))):
        m = frontwheel.road_frame(psi, phi, u)
        heights.append(np.einsum("...j,...j->...", m[..., 2, :], p))
    np.testing.assert_allclose(heights[0], heights[1], atol=1e-14)
    # left and right exchanged: ψ changes sign
    np.testing.assert_allclose(frontwheel.body_roll_angle(xr, yr, zr, xl, yl, zl, c, phi, 1.0), -psi, atol=1e-15)
    printed = np.arctan((zr - zl) / (yr + yl + 2 * c))
    assert np.max(np.abs(printed - psi)) > 1e-3  # the print drops the pitch
