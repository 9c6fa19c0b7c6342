"""Section 3 quantities: signs and conventions of (8), (9), (15) on cases worked by hand."""
import numpy as np
import pytest

import frontwheel as fw

DEG = np.pi / 180


@pytest.mark.parametrize("u", [1.0, -1.0])
def test_level_road_gives_back_steer_and_camber(u):
    a, s = 12 * DEG, 2 * DEG
    assert fw.ground_camber(a, s, 0.0, 0.0, u) == pytest.approx(s, abs=1e-15)
    # camber tilts the wheel plane about x_r: its trace on a level road is still at α
    assert fw.ground_steer_angle(a, s, 0.0, 0.0, u) == pytest.approx(a, abs=1e-15)


def test_body_roll_changes_ground_camber_opposite_on_the_two_sides():
    # ψ > 0 tilts the road normal towards the vehicle's left in both body frames (see test_frames):
    # the body is rolled to the right, as in a left turn.  A wheel upright in the body leans with it:
    # the right (outer) wheel's top goes outward, the left one's inward, so σ_R = -u ψ.
    psi = 3 * DEG
    left = fw.ground_camber(0.0, 0.0, psi, 0.0, 1.0)
    right = fw.ground_camber(0.0, 0.0, psi, 0.0, -1.0)
    assert left == pytest.approx(-psi, abs=1e-15) and right == pytest.approx(psi, abs=1e-15)


def test_mirror_parity_of_the_ground_angles():
    a, s, psi, phi = 0.3, 0.05, 0.04, 0.02
    assert fw.ground_steer_angle(-a, s, -psi, phi, -1.0) == pytest.approx(-fw.ground_steer_angle(a, s, psi, phi, 1.0), abs=1e-15)
    assert fw.ground_camber(-a, s, -psi, phi, -1.0) == pytest.approx(fw.ground_camber(a, s, psi, phi, 1.0), abs=1e-15)


def test_ground_steer_is_close_to_steer_for_small_roll_and_pitch():
    # the paper's Fig. 9 remark: the two are very close in practice
    a = np.linspace(-35, 35, 71) * DEG
    aR = fw.ground_steer_angle(a, 1 * DEG, 3 * DEG, 1 * DEG, 1.0)
    assert np.max(np.abs(aR - a)) < 0.5 * DEG


def test_ground_camber_is_two_argument_near_ninety_degrees():
    # asin of a rounded value past 1 would give NaN; the atan2 form stays finite and exact
    s = np.array([89.999999, 90.0, 90.000001]) * DEG
    got = fw.ground_camber(0.0, s, 0.0, 0.0, 1.0)
    assert np.all(np.isfinite(got))
    np.testing.assert_allclose(got, np.minimum(s, np.pi - s), atol=1e-15)


def test_front_slip_angle_is_heading_minus_travel():
    assert fw.front_slip_angle(0.10, 0.04) == pytest.approx(0.06, abs=1e-17)


def test_contact_travel_straight_ahead_and_in_a_turn():
    # straight running: the contact centre travels along the body, θ_W = -β (β is heading minus travel)
    assert fw.contact_travel_angle(20.0, 0.02, 0.0, 1.2, 0.6, 0.0, 0.15, 0.0, 0.0, 1.0) == pytest.approx(-0.02, abs=1e-15)
    # a left turn (yaw rate > 0) swings the front contact points to the left on both sides
    for u in (1.0, -1.0):
        assert fw.contact_travel_angle(20.0, 0.0, 0.3, 1.2, 0.6, 0.0, 0.15, 0.0, 0.0, u) > 0
    # the inner (left) wheel's contact centre is nearer the turn centre: it travels slower
    left = fw.contact_speed(20.0, 0.0, 0.3, 0.6, 0.15, 0.0, 0.0, 1.0)
    right = fw.contact_speed(20.0, 0.0, 0.3, 0.6, 0.15, 0.0, 0.0, -1.0)
    assert left < 20.0 < right


def test_wheel_spin_rate_is_the_corrected_13():
    # ω r_e = V_F cos β_F: a wheel sliding sideways (β_F -> 90°) stops spinning
    assert fw.wheel_spin_rate(20.0, 0.0, 0.3) == pytest.approx(20.0 / 0.3, rel=1e-15)
    assert fw.wheel_spin_rate(20.0, np.pi / 2, 0.3) == pytest.approx(0.0, abs=1e-12)
    assert fw.wheel_spin_rate(20.0, 0.1, 0.3) == pytest.approx(20.0 * np.cos(0.1) / 0.3, rel=1e-15)


def test_contact_speed_times_cos_theta_W_is_the_longitudinal_velocity():
    args = (25.0, 0.03, 0.4, 1.3, 0.7, 0.05, 0.2, 0.04, 0.02, 1.0)
    tw = fw.contact_travel_angle(*args)
    V, beta, r, a, c, xe, ye, psi, phi, u = args
    vf = fw.contact_speed(V, beta, r, c, ye, phi, tw, u)
    vx = V * np.cos(beta) - u * r * (c + ye) * np.cos(phi)
    assert vf * np.cos(tw) == pytest.approx(vx, rel=1e-14)


@pytest.mark.parametrize("u", [1.0, -1.0])
def test_spindle_points_outward_and_swings_back_on_a_left_steer(u):
    eps = 80 * DEG
    s0 = fw.spindle_direction_kingpin(eps, 0.0, u)
    np.testing.assert_allclose(s0, [0.0, np.sin(eps), -np.cos(eps)], atol=1e-16)
    s = fw.spindle_direction_kingpin(eps, 10 * DEG, u)
    # a left steer turns the left spindle's outer end rearward (-x) and the right one's forward
    assert np.sign(s[0]) == -u
    assert np.linalg.norm(s) == pytest.approx(1.0, abs=1e-15)


def test_kingpin_rotation_angle_reproduces_the_steer_angle():
    """α_K from (11), put back into (10) and (6): the wheel plane's horizontal trace is at α."""
    lam, tk, eps = 9 * DEG, 3 * DEG, 80 * DEG
    for u in (1.0, -1.0):
        for alpha in np.array([-35.0, -10.0, 0.0, 5.0, 30.0]) * DEG:
            ak = fw.kingpin_rotation_angle(alpha, lam, tk, eps, u)
            s = fw.kingpin_frame(lam, tk).T @ fw.spindle_direction_kingpin(eps, ak, u)
            heading = u * np.arctan2(-s[0], s[1])  # own-frame angle of s x z, times u
            assert heading == pytest.approx(alpha, abs=1e-14)
            assert abs(ak - alpha) < 3 * DEG  # the branch of a steering wheel (Fig. 13: close to α)


def test_kingpin_rotation_angle_is_nan_where_no_rotation_reaches_alpha():
    # a spindle along the kingpin (ε = 0) cannot steer the wheel at all: NaN, with NumPy's warning
    with pytest.warns(RuntimeWarning):
        assert np.isnan(fw.kingpin_rotation_angle(0.3, 0.1, 0.05, 0.0, 1.0))


def test_arm_angles_give_back_the_frame_angle():
    # a lower arm of 0.4 m at θ_L = 5°, φ_L = 3°, θ_oa = -12°: its tip A, then (16)
    tL, pL, toa, l = 5 * DEG, 3 * DEG, -12 * DEG, 0.4
    A = fw.lower_arm_frame(tL, pL, toa).T @ np.array([0.0, l, 0.0])
    assert fw.lower_arm_angle(*A, tL, pL, l) == pytest.approx(toa, abs=1e-15)
    C = np.array([0.02, 0.1, 0.3])
    B = C + fw.upper_arm_frame(tL, pL, 0.2).T @ np.array([0.0, 0.3, 0.0])
    assert fw.upper_arm_angle(*B, *C, tL, pL, 0.3) == pytest.approx(0.2, abs=1e-15)
    # a tip farther from the x y' plane than the arm is long has no angle: NaN
    with pytest.warns(RuntimeWarning):
        assert np.isnan(fw.lower_arm_angle(0.0, 0.1, -0.5, 0.0, 0.0, 0.4))


# --- (18)-(22): tie rod and spring -------------------------------------------------------------

import frontwheel.numpy as fwn  # noqa: E402

BOTH = pytest.mark.parametrize("mod", [fw, fwn], ids=["compiled", "numpy"])


@BOTH
def test_direction_cosines_point_from_the_first_end_to_the_second(mod):
    h, i = np.array([0.1, 0.3, 0.0]), np.array([0.1 + 0.03, 0.3 - 0.04, 0.0])  # I is 5 cm from H
    np.testing.assert_allclose(mod.tie_rod_direction(h, i), [0.6, -0.8, 0.0], rtol=0, atol=1e-15)
    p, q = np.array([0.0, 0.2, 0.0]), np.array([0.0, 0.2, 0.35])  # Q straight above P
    np.testing.assert_allclose(mod.spring_direction(p, q), [0.0, 0.0, 1.0], rtol=0, atol=1e-15)
    assert mod.spring_length(p, q) == pytest.approx(0.35, abs=1e-16)
    assert mod.spring_length(q, p) == mod.spring_length(p, q)


@BOTH
def test_spring_deflection_is_positive_in_compression(mod):
    assert mod.spring_deflection(0.40, 0.35) == pytest.approx(0.05, abs=1e-16)
    assert mod.spring_deflection(0.40, 0.45) == pytest.approx(-0.05, abs=1e-16)
    assert mod.spring_deflection(0.40, 0.40) == 0.0


@BOTH
def test_spring_seat_is_on_OA_at_l_P(mod):
    a = np.array([0.02, 0.36, -0.15])
    l_L = np.linalg.norm(a)
    p = mod.spring_seat(a, 0.5 * l_L, l_L)
    np.testing.assert_allclose(p, a / 2, rtol=0, atol=1e-16)
    np.testing.assert_allclose(mod.spring_seat(a, l_L, l_L), a, rtol=0, atol=1e-16)
    assert np.linalg.norm(mod.spring_seat(a, 0.2, l_L)) == pytest.approx(0.2, rel=1e-15)


@BOTH
def test_one_point_broadcasts_against_many(mod):
    q = np.array([0.0, 0.1, 0.4])  # the body-side end, fixed
    p = np.stack([np.zeros(7), np.full(7, 0.2), np.linspace(-0.05, 0.05, 7)], axis=-1)  # the seat moves
    got = mod.spring_length(p, q)
    assert got.shape == (7,)
    np.testing.assert_allclose(got, np.linalg.norm(q - p, axis=-1), rtol=2e-16)
    d = mod.spring_direction(p[:, None, :], q[None, None, :])
    assert d.shape == (7, 1, 3)


@BOTH
def test_a_point_must_have_three_coordinates(mod):
    with pytest.raises(ValueError):
        mod.spring_length(np.zeros(2), np.zeros(3))
    with pytest.raises(ValueError):
        mod.tie_rod_direction(np.zeros((4, 3)), np.zeros((4, 4)))
    with pytest.raises(ValueError):
        mod.spring_seat(0.3, 0.1, 0.3)  # a is the point A, not a number


@BOTH
def test_coincident_ends_give_nan_direction(mod):
    with np.errstate(invalid="ignore", divide="ignore"):
        d = mod.tie_rod_direction(np.array([[0.1, 0.3, 0.0], [0.1, 0.3, 0.0]]), np.array([[0.1, 0.3, 0.0], [0.2, 0.3, 0.0]]))
    assert np.isnan(d[0]).all()
    np.testing.assert_allclose(d[1], [1.0, 0.0, 0.0], rtol=0, atol=2.3e-16)
