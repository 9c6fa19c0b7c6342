"""The wheel's kernels (23)-(48) against a plain-NumPy computation from the definitions, at 10^4 random
states on both sides, to 1e-12 relative.

Nothing here comes from SymPy: each force is written as the text defines it, a vector in road axes
(N along the road normal, C and S_C to the vehicle's left of the direction of travel θ_W and of the
ground heading α_R, R against the travel), and rotated into the wheel frame by the matrix (7) (the
compiled `wheel_from_road`, verified against the paper and the frames (1), (4) in the audit).  The
points of action lie on the road plane at the stated distances from E'; moments are u (r × F) about
the wheel centre (the right side's coordinates are mirrored, so a coordinate cross product is the
physical moment times u); the gyroscopic moment is -Ω × H of a spinning, steered wheel.
"""
from __future__ import annotations

import numpy as np
import pytest

import frontwheel
from derive.symbols import BY_NAME

N_STATES = 10_000
RTOL = 1e-12


def draw(rng, *names):
    return {n: rng.uniform(*BY_NAME[n].domain, N_STATES) for n in names}


@pytest.fixture(params=[1.0, -1.0], ids=["left", "right"])
def state(request):
    rng = np.random.default_rng(2300 + int(request.param))
    s = draw(rng, "alpha", "sigma", "psi", "phi", "theta_W", "alpha_R", "N", "C_force", "R_force", "S_C",
             "k_Tu", "k_Tv", "r", "d_2", "d_3", "d_star", "W_W", "g", "x_k_r_dd", "y_k_r_dd", "z_k_r_dd", "V_F", "rho",
             "x_e", "y_e", "z_e")
    s["u"] = np.full(N_STATES, request.param)
    return s


def road_vectors(s):
    """(n, 4, 3): N, C, R, S_C in the side's own road axes, as the text defines them."""
    u, tw, ar = s["u"], s["theta_W"], s["alpha_R"]
    zero = np.zeros_like(u)
    n = np.stack([zero, zero, s["N"]], -1)
    c = s["C_force"][:, None] * np.stack([-np.sin(tw), u * np.cos(tw), zero], -1)
    r = -s["R_force"][:, None] * np.stack([np.cos(tw), u * np.sin(tw), zero], -1)
    sc = s["S_C"][:, None] * np.stack([-np.sin(ar), u * np.cos(ar), zero], -1)
    return np.stack([n, c, r, sc], 1)


def road_to_wheel(s):
    return frontwheel.wheel_from_road(s["alpha"], s["sigma"], s["psi"], s["phi"], s["u"])


def in_wheel(s, v):
    return np.einsum("nij,n...j->n...i", road_to_wheel(s), v)


def forces_wheel(s):
    return in_wheel(s, road_vectors(s))


def assert_close(got, want, what):
    scale = np.max(np.abs(want).reshape(len(want), -1), axis=1).reshape((-1,) + (1,) * (want.ndim - 1))
    err = np.max(np.abs(got - want) / scale)
    assert err <= RTOL, f"{what}: max relative difference {err:.2e} > {RTOL}"


def test_road_forces(state):
    s = state
    got = frontwheel.road_forces_wheel_frame(s["N"], s["C_force"], s["R_force"], s["S_C"], s["alpha"], s["sigma"],
                                             s["psi"], s["phi"], s["theta_W"], s["alpha_R"], s["u"])
    want = forces_wheel(s)
    assert_close(got, want, "(23)-(26)")
    # each force's wheel-frame components have the force's magnitude
    mags = np.abs(np.stack([s["N"], s["C_force"], s["R_force"], s["S_C"]], 1))
    np.testing.assert_allclose(np.linalg.norm(got, axis=-1), mags, rtol=1e-13)


def test_tyre_deflection_and_effective_radius(state):
    s = state
    f = forces_wheel(s)
    want = np.stack([f[:, :, 1].sum(1) / s["k_Tu"], f[:, :, 2].sum(1) / s["k_Tv"]], -1)
    got = frontwheel.tyre_deflection(s["N"], s["C_force"], s["R_force"], s["S_C"], s["alpha"], s["sigma"], s["psi"],
                                     s["phi"], s["theta_W"], s["alpha_R"], s["k_Tu"], s["k_Tv"], s["u"])
    assert_close(got, want, "(27)-(28)")
    np.testing.assert_allclose(frontwheel.effective_radius(s["r"], got[:, 1]), s["r"] - got[:, 1], rtol=1e-15)


def test_deflected_contact_centre(state):
    """E' = E + Δ_u ŷ_r + Δ_v ẑ_r: the contact centre moves with the tyre's deformation along the wheel
    frame's axes (rows 2 and 3 of (4), the wheel frame in body coordinates)."""
    s = state
    rng = np.random.default_rng(30)
    du, dv = rng.uniform(-0.03, 0.03, N_STATES), rng.uniform(0.0, 0.04, N_STATES)
    m = frontwheel.wheel_frame(s["alpha"], s["sigma"], s["u"])
    e = np.stack([s["x_e"], s["y_e"], s["z_e"]], -1)
    want = e + du[:, None] * m[:, 1, :] + dv[:, None] * m[:, 2, :]
    got = frontwheel.deflected_contact_centre(e, du, dv, s["alpha"], s["sigma"], s["u"])
    assert_close(got, want, "(30)")


def test_points_of_action(state):
    """E'' = E' + d'' t_W (ahead along the travel), E''' = E' - d''' t_W, E* = E' - d* t_R (behind along
    the ground heading), t_W and t_R the road-plane unit vectors rotated by (7)."""
    s = state
    rng = np.random.default_rng(31)
    ep = np.stack([rng.uniform(-0.2, 0.2, N_STATES), rng.uniform(0.05, 0.4, N_STATES),
                   rng.uniform(-0.5, -0.1, N_STATES)], -1)
    u, zero = s["u"], np.zeros(N_STATES)
    t_w = in_wheel(s, np.stack([np.cos(s["theta_W"]), u * np.sin(s["theta_W"]), zero], -1))
    t_r = in_wheel(s, np.stack([np.cos(s["alpha_R"]), u * np.sin(s["alpha_R"]), zero], -1))
    want = np.stack([ep + s["d_2"][:, None] * t_w, ep - s["d_3"][:, None] * t_w, ep - s["d_star"][:, None] * t_r], 1)
    got = frontwheel.force_application_points(ep, s["d_2"], s["d_3"], s["d_star"], s["alpha"], s["sigma"], s["psi"],
                                              s["phi"], s["theta_W"], s["alpha_R"], s["u"])
    assert_close(got, want, "(31)-(33)")


def test_spindle_force(state):
    """Newton for the wheel: (W_W/g)(a* + V_F²/ρ n_W) = ΣF_road + F_spindle, n_W to the left of the travel."""
    s = state
    u, zero = s["u"], np.zeros(N_STATES)
    n_w = in_wheel(s, np.stack([-np.sin(s["theta_W"]), u * np.cos(s["theta_W"]), zero], -1))
    a = np.stack([s["x_k_r_dd"], s["y_k_r_dd"], s["z_k_r_dd"]], -1) + (s["V_F"] ** 2 / s["rho"])[:, None] * n_w
    want = (s["W_W"] / s["g"])[:, None] * a - forces_wheel(s).sum(1)
    got = frontwheel.spindle_force(s["W_W"], s["g"], s["x_k_r_dd"], s["y_k_r_dd"], s["z_k_r_dd"], s["V_F"], s["rho"],
                                   s["N"], s["C_force"], s["R_force"], s["S_C"], s["alpha"], s["sigma"], s["psi"],
                                   s["phi"], s["theta_W"], s["alpha_R"], s["u"])
    assert_close(got, want, "(34)-(36)")


@pytest.fixture
def wheel_state(state):
    """The state with what the rotational equations (37)-(39) take besides the forces."""
    s = dict(state)
    rng = np.random.default_rng(37 + int(s["u"][0]))
    s.update(draw(rng, "Delta_u", "r_e", "J_W", "J_W_p", "phi_star_x_dd", "phi_star_z_dd", "M_a", "M_psi",
                  "lambda_Ma_r", "mu_Ma_r", "nu_Ma_r", "lambda_Mpsi_r", "mu_Mpsi_r", "nu_Mpsi_r"))
    return s


def road_moments(s):
    """(n, 3): the physical moment about the wheel centre K of the four road forces at their points of
    action, components about the own axes x_r, y_r, z_r: u Σ (P - K) × F with P - K = E' - K + the offset
    on the road (K = E' - Δ_u ŷ_r + r_e ẑ_r)."""
    u, zero = s["u"], np.zeros(N_STATES)
    t_w = in_wheel(s, np.stack([np.cos(s["theta_W"]), u * np.sin(s["theta_W"]), zero], -1))
    t_r = in_wheel(s, np.stack([np.cos(s["alpha_R"]), u * np.sin(s["alpha_R"]), zero], -1))
    e_from_k = np.stack([zero, s["Delta_u"], -s["r_e"]], -1)
    arms = np.stack([e_from_k + s["d_2"][:, None] * t_w, e_from_k - s["d_3"][:, None] * t_w,
                     e_from_k - s["d_3"][:, None] * t_w, e_from_k - s["d_star"][:, None] * t_r], 1)
    return u[:, None] * np.cross(arms, forces_wheel(s)).sum(1)


def forces_args(s):
    return (s["N"], s["C_force"], s["R_force"], s["S_C"], s["alpha"], s["sigma"], s["psi"], s["phi"], s["theta_W"],
            s["alpha_R"], s["d_2"], s["d_3"], s["d_star"], s["Delta_u"], s["r_e"])


def test_spindle_moments(wheel_state):
    """J'_W φ̈*_i = (road moments)_i + u M_Wi + M_α λ_i + M_ψ λψ_i (i = x, z), solved for M_Wx, M_Wz."""
    s = wheel_state
    m = road_moments(s)
    want = np.stack([s["u"] * (s["J_W_p"] * s["phi_star_x_dd"] - m[:, 0] - s["M_a"] * s["lambda_Ma_r"]
                               - s["M_psi"] * s["lambda_Mpsi_r"]),
                     s["u"] * (s["J_W_p"] * s["phi_star_z_dd"] - m[:, 2] - s["M_a"] * s["nu_Ma_r"]
                               - s["M_psi"] * s["nu_Mpsi_r"])], -1)
    got = frontwheel.spindle_moments(s["phi_star_x_dd"], s["phi_star_z_dd"], *forces_args(s), s["J_W_p"], s["M_a"],
                                     s["lambda_Ma_r"], s["nu_Ma_r"], s["M_psi"], s["lambda_Mpsi_r"], s["nu_Mpsi_r"],
                                     s["u"])
    # a balance: measured against the sizes of its terms (it can cancel), as the kernel tests do
    size = np.abs(s["J_W_p"] * s["phi_star_x_dd"]) + np.abs(m).max(1) * 8 + np.abs(s["M_a"]) + np.abs(s["M_psi"])
    assert np.max(np.abs(got - want) / size[:, None]) <= RTOL


def test_wheel_spin_acceleration(wheel_state):
    """J_W φ̈*_y = (road moments)_y + M_α μ + M_ψ μψ: no spindle moment about the spin axis."""
    s = wheel_state
    m = road_moments(s)
    want = (m[:, 1] + s["M_a"] * s["mu_Ma_r"] + s["M_psi"] * s["mu_Mpsi_r"]) / s["J_W"]
    got = frontwheel.wheel_spin_acceleration(*forces_args(s), s["J_W"], s["M_a"], s["mu_Ma_r"], s["M_psi"],
                                             s["mu_Mpsi_r"], s["u"])
    size = (np.abs(m).max(1) * 8 + np.abs(s["M_a"]) + np.abs(s["M_psi"])) / s["J_W"]
    assert np.max(np.abs(got - want) / size) <= RTOL


# --- (41)-(48): the gyroscopic moments, as -Ω × H of the spinning wheel in right-handed vehicle axes ----------

MIRROR = np.diag([1.0, -1.0, 1.0])  # a side's own axes from right-handed vehicle axes (x forward, y left, z up)


@pytest.fixture
def gyro_state(state):
    s = dict(state)
    rng = np.random.default_rng(41 + int(s["u"][0]))
    s.update(draw(rng, "lam", "theta_K", "eps", "alpha_K", "J_W", "J_W_p", "omega", "alpha_K_dot", "psi_dot"))
    return s


def own(s, v):
    """Vectors (polar or axial, as right-hand components) in right-handed vehicle axes -> the side's own axes."""
    return np.where((s["u"] > 0)[:, None], v, v @ MIRROR)


def spinning_wheel(s, rate):
    """(spindle in vehicle axes, H of the wheel spinning forward at ω and turning at ``rate`` (vehicle axes))."""
    m_k = frontwheel.kingpin_frame(s["lam"], s["theta_K"])
    spindle = own(s, np.einsum("nji,nj->ni", m_k, frontwheel.spindle_direction_kingpin(s["eps"], s["alpha_K"], s["u"])))
    to_left = s["u"][:, None] * spindle  # the spin axis pointing to the vehicle's left, both wheels
    omega = s["omega"][:, None] * to_left + rate  # rolling forward: the angular velocity points left
    along = np.sum(omega * spindle, -1)[:, None] * spindle
    return spindle, s["J_W"][:, None] * along + s["J_W_p"][:, None] * (omega - along)


def in_body(s, cosines):
    """A direction given in the wheel frame, in the side's body axes: (4) transposed."""
    return np.einsum("nji,nj->ni", frontwheel.wheel_frame(s["alpha"], s["sigma"], s["u"]), cosines)


def test_steering_gyroscopic_moment_is_minus_the_steer_rate_cross_H(gyro_state):
    """(41)-(43): M_α along (43) is -α̇_K k × H, k the kingpin (up, left steer positive on both wheels),
    H the angular momentum of the wheel spinning forward at ω and steered at α̇_K."""
    s = gyro_state
    k = own(s, frontwheel.kingpin_frame(s["lam"], s["theta_K"])[:, 2, :])
    rate = s["alpha_K_dot"][:, None] * k
    _, h = spinning_wheel(s, rate)
    want = own(s, -np.cross(rate, h))
    m = frontwheel.steer_gyro_moment(s["J_W"], s["J_W_p"], s["omega"], s["alpha_K_dot"], s["eps"], s["u"])
    d = frontwheel.steer_gyro_direction(s["alpha"], s["sigma"], s["lam"], s["theta_K"], s["alpha_K"], s["u"])
    assert_close(m[:, None] * in_body(s, d), want, "(42) along (43)")
    np.testing.assert_allclose(np.linalg.norm(d, axis=-1), 1.0, rtol=1e-14)


def test_roll_gyroscopic_moment_is_minus_the_roll_rate_cross_H(gyro_state):
    """(44)-(48): M_ψ along (48) is -ψ̇ x × H, the body rolling at ψ̇ about the forward axis (ψ positive for both
    wheels in the sense (1) gives it: the body turned by +ψ about x relative to the road)."""
    s = gyro_state
    rate = s["psi_dot"][:, None] * np.array([1.0, 0.0, 0.0])
    _, h = spinning_wheel(s, rate)
    want = own(s, -np.cross(rate, h))
    m = frontwheel.roll_gyro_moment(s["J_W"], s["J_W_p"], s["omega"], s["psi_dot"], s["theta_K"], s["eps"],
                                    s["alpha_K"], s["u"])
    d = frontwheel.roll_gyro_direction(s["alpha"], s["sigma"], s["lam"], s["theta_K"], s["eps"], s["alpha_K"], s["u"])
    assert_close(m[:, None] * in_body(s, d), want, "(46) along (48)")


def test_the_roll_rate_sense_is_the_one_of_the_road_frame():
    """The body's angular velocity relative to the road, from (1) by finite differences, is +ψ̇ along the
    forward axis in right-handed vehicle axes on both wheels (the sense the roll test above assumes)."""
    for u in (1.0, -1.0):
        h = 1e-6
        # body axes in road coordinates are the columns of (1); in vehicle axes through the side's mirror
        r = [MIRROR @ frontwheel.road_frame(p, 0.0, u) @ MIRROR if u < 0 else frontwheel.road_frame(p, 0.0, u)
             for p in (-h, h)]
        w = (r[1] - r[0]) / (2 * h)  # d/dψ of the body's orientation at ψ = 0: the skew matrix of its axis
        np.testing.assert_allclose([w[2, 1], w[0, 2], w[1, 0]], [1.0, 0.0, 0.0], atol=1e-8)
