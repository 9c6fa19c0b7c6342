"""The MuJoCo reference corner (reference/mujoco_corner.py), the independent engine the motion is checked against:
it builds for the shipped corners, its linkage is the project's (the closure's camber, toe, spring length and lower
arm angle against MuJoCo's own constraints, to 1e-9), its spring and tyre are the linear elements they are said to
be, its static state is MuJoCo's, it conserves energy, and its wheel-hop frequency and road-step response are
converged and insensitive to the small masses the paper's massless links are given.  MuJoCo is the `test` extra,
installed by `make test`; without it these tests skip, except under CI=true, where they fail."""
import math
import os

import numpy as np
import pytest

from frontwheel import closure, geometry as geo

try:
    import mujoco
except ImportError:  # pragma: no cover - the extra is installed by `make test`
    if os.environ.get("CI") == "true":
        raise
    pytest.skip("mujoco (the test extra) is missing: pip install 'frontwheel[test]'", allow_module_level=True)

from reference import mujoco_corner as mj  # noqa: E402

CORNERS = {"sedan": None, "generic": 0.3, "hmmwv": None}  # name -> tyre radius to give (the Generic has none)


def corner(name="sedan", **changes):
    g = geo.example(name, CORNERS[name])
    return mj.build(g, mj.example_parameters(name, **changes))


@pytest.fixture(scope="module")
def sedan():
    return corner("sedan")


@pytest.fixture(scope="module")
def undamped():
    return corner("sedan", damping=0.0)


@pytest.mark.parametrize("name", sorted(CORNERS))
def test_builds_with_two_freedoms_closed_at_the_design_pose(name):
    """The model compiles for each shipped corner (the HMMWV's tie rod at the inner joint its Pitman linkage puts it
    at, at its design angle); at qpos0 the constraints hold; they leave two freedoms (travel and spin)."""
    c = corner(name)
    m, d = c.model, mujoco.MjData(c.model)
    mujoco.mj_forward(m, d)
    assert m.nv == 6 and d.nefc == 4
    assert np.max(np.abs(d.efc_pos[:d.nefc])) < 1e-12
    assert np.linalg.matrix_rank(mj._efc_dense(c, d), tol=1e-9) == 4
    np.testing.assert_allclose(d.xpos[c.ids["wheel"]], c.geometry.wheel_centre, atol=1e-15)


def lower_angles(g, steering=0.0, n=21):
    """Lower-arm angles (MuJoCo's hinge, about lower_front - lower_back, from the design pose) spanning ±50 mm of
    wheel travel at the steering input, from the closure's θ_oa (which turns the other way)."""
    c = closure.solve(g, np.array([-0.05, 0.05]), steering)
    lo, hi = sorted(-(c.theta_oa - closure.solve(g, 0.0).theta_oa))
    return np.linspace(lo, hi, n)


@pytest.mark.parametrize("name,steering", [("sedan", 0.0), ("sedan", 0.01), ("generic", 0.0), ("hmmwv", 0.0),
                                           ("hmmwv", 0.1)])
def test_kinematics_agree_with_the_closure(name, steering):
    """Over ±50 mm of travel, the MuJoCo linkage closed by Newton's method on MuJoCo's own constraint residuals
    gives, at each lower arm angle, the wheel centre, camber, toe-in and spring length that frontwheel.closure
    gives at that wheel centre height, and the closure's lower arm angle is the hinge's: the same linkage.  Steering
    held off its design input too (rack travel 10 mm; the HMMWV's Pitman arm 0.1 rad)."""
    g = geo.example(name, CORNERS[name])
    c = mj.build(g, mj.example_parameters(name, steering=steering))
    d = mujoco.MjData(c.model)
    rows = []
    for a in lower_angles(g, steering):
        mj.assemble(c, d, a)
        w = mj.wheel_pose(c, d)
        rows.append((a, *w["K"], w["camber"], w["toe_in"], w["spring_length"]))
    a, x, y, z, camber, toe, spring = np.array(rows).T
    ref = closure.solve(g, z - g.wheel_centre[2], steering)
    assert ref.ok.all()
    assert min(z - g.wheel_centre[2]) < -0.049 and max(z - g.wheel_centre[2]) > 0.049
    K = ref.K + ref.corner.paper.origin
    np.testing.assert_allclose(np.c_[x, y, z], K, rtol=0, atol=1e-9)
    design = closure.solve(g, 0.0)  # MuJoCo's qpos0: the lower arm at its design angle (no steering)
    np.testing.assert_allclose(-(ref.theta_oa - design.theta_oa), a, rtol=0, atol=1e-9)
    np.testing.assert_allclose(camber, ref.camber, rtol=0, atol=1e-6)
    np.testing.assert_allclose(toe, ref.toe_in, rtol=0, atol=1e-6)
    np.testing.assert_allclose(spring, ref.spring_length, rtol=0, atol=1e-9)
    assert np.ptp(camber) > 1e-3 and np.ptp(toe) > 1e-4  # the check sees the linkage's own camber and toe change


def test_spring_tendon_is_the_linear_spring_about_its_free_length(undamped):
    """MuJoCo's tendon spring with one springlength is F = k_S (l_S(0) - L) along the tendon: its virtual work along
    the closed mechanism is F dL/dθ (dL/dθ by central differences of the lower arm's angle), at poses in rebound
    (longer than free) and in bump (shorter)."""
    c = undamped
    g, h = c.geometry, 1e-6
    lengths = []
    for a in (-0.1, 0.1):
        d = mujoco.MjData(c.model)
        mj.assemble(c, d, a)
        mujoco.mj_forward(c.model, d)
        L, work = d.ten_length[c.ids["spring"]], mj.mechanism_direction(c, d) @ d.qfrc_passive
        lengths.append(L)
        rate = []
        for sign in (1, -1):
            e = mujoco.MjData(c.model)
            mj.assemble(c, e, a + sign * h)
            rate.append(e.ten_length[c.ids["spring"]])
        np.testing.assert_allclose(work, g.spring_rate * (g.spring_free_length - L) * (rate[0] - rate[1]) / (2 * h),
                                   rtol=1e-6)
    assert min(lengths) < g.spring_free_length < max(lengths)


def test_tyre_is_a_linear_conservative_vertical_spring(undamped):
    """The tyre adds k_T max(0, z_road - z_E) at the wheel's lowest point: linear in the deflection (its
    generalised force along the mechanism proportional to it, zero off the road), and the gradient of
    k_T deflection^2 / 2 (its virtual work along the mechanism equals the potential's rate there)."""
    c = undamped
    d = mujoco.MjData(c.model)
    mj.assemble(c, d, 0.05)
    mujoco.mj_forward(c.model, d)
    v = mj.mechanism_direction(c, d)
    zE = mj.contact_point(c, d)[2]

    def tyre_work(deflection):
        c.road = zE + deflection
        mujoco.mj_forward(c.model, d)
        without = d.qfrc_passive.copy()
        with mj.tyre(c):
            mujoco.mj_forward(c.model, d)
        return v @ (d.qfrc_passive - without)

    w = np.array([tyre_work(x) for x in (0.001, 0.01, 0.02)])
    np.testing.assert_allclose(w / w[0], [1.0, 10.0, 20.0], rtol=1e-12)
    assert tyre_work(-0.001) == 0.0
    # the potential's rate along the mechanism, by central differences of the lower arm's angle
    deflection, h = 0.01, 1e-6
    c.road = zE + deflection
    V = []
    for sign in (1, -1):
        e = mujoco.MjData(c.model)
        mj.assemble(c, e, 0.05 + sign * h)
        V.append(0.5 * c.params.tyre_rate * (c.road - mj.contact_point(c, e)[2]) ** 2)
    np.testing.assert_allclose(tyre_work(deflection), -(V[0] - V[1]) / (2 * h), rtol=1e-6)
    c.road = 0.0


def test_static_state_stays_put(sedan):
    """The static state at the default tyre load (the Sedan's quarter weight): the tyre carries that load, MuJoCo's
    accelerations vanish, and 0.1 s of simulation leaves the wheel where it was."""
    c = sedan
    d = mj.static(c)
    assert abs(mj.tyre_force(c, d) - mj.design_tyre_load(c)) < 1e-3 * mj.design_tyre_load(c)
    assert np.max(np.abs(mj.accelerations(c, d))) < 1e-6
    z = d.xpos[c.ids["wheel"], 2]
    with mj.tyre(c):
        for _ in range(1000):
            mujoco.mj_step(c.model, d)
    assert abs(d.xpos[c.ids["wheel"], 2] - z) < 1e-9
    assert np.max(np.abs(d.qvel)) < 1e-6


def test_quarter_car_static_and_modes():
    """With the Sedan's quarter (312.5 kg) on a vertical slide: the tyre carries the whole weight at rest, and the
    two modes are the body's (near the textbook sqrt(ride rate / M)) and the wheel hop (near the fixed body's)."""
    c = corner("sedan", sprung_mass=mj.SEDAN_QUARTER)
    d = mj.static(c)
    assert abs(mj.tyre_force(c, d) - mj.design_tyre_load(c)) < 1e-6 * mj.design_tyre_load(c)
    assert np.max(np.abs(mj.accelerations(c, d))) < 1e-6
    (body, _), _ = mj.modes(c, d)
    hop, fixed = mj.hop_frequency(c, d), mj.hop_frequency(corner("sedan"))
    assert abs(hop - fixed) < 0.02 * fixed
    g = c.geometry
    mr = float(closure.solve(g, d.xpos[c.ids["wheel"], 2] - g.wheel_centre[2] - d.qpos[0]).motion_ratio)
    ride = 1 / (1 / (g.spring_rate * mr ** 2) + 1 / c.params.tyre_rate)
    assert abs(body - math.sqrt(ride / mj.SEDAN_QUARTER) / (2 * math.pi)) < 0.03 * body


def test_energy_is_conserved_without_damping(undamped):
    """Damping off, the tyre in contact throughout, the wheel oscillating about its static state (the lower arm at
    0.5 rad/s, the wheel spinning at 50 rad/s): over 1 s at a 50 µs step the total energy (MuJoCo's potential and
    kinetic, plus the tyre's) drifts by less than 1e-6 of the oscillation's energy."""
    c = mj.with_params(undamped, timestep=5e-5)
    d = mj.static(c)
    d.qvel[:] = 0.5 * mj.mechanism_direction(c, d)
    d.qvel[c.ids["spin"]] += 50.0
    E0, drift, swing = mj.energy(c, d), 0.0, []
    with mj.tyre(c):
        for k in range(20000):
            mujoco.mj_step(c.model, d)
            if k % 20 == 19:
                assert mj.tyre_force(c, d) > 0.0
                E = mj.energy(c, d)
                drift = max(drift, abs(E - E0))
                swing.append(d.energy[1])
    oscillation = max(swing) - min(swing)  # the kinetic energy the hop exchanges (the spin's is constant)
    assert oscillation > 0.1
    assert drift < 1e-6 * oscillation


def test_hop_frequency_from_linearisation_and_free_response_agree(undamped):
    """The wheel-hop natural frequency from mjd_transitionFD's eigenvalues and from a free response's zero crossings
    agree to 0.5 % (they agree far better: the bound is the issue's)."""
    f_lin = mj.hop_frequency(undamped)
    f_free = mj.free_response_frequency(undamped)
    assert 10 < f_lin < 30
    assert abs(f_free - f_lin) < 0.005 * f_lin
    assert abs(f_free - f_lin) < 1e-4 * f_lin


def test_hop_frequency_insensitive_to_the_links_small_masses(undamped):
    """Halving the small masses and inertias the massless arms and upright are given moves the hop frequency by
    less than 0.05 %; Chrono's own masses for them (4 kg together) move it by several per cent: the test can see
    the links' mass."""
    f = mj.hop_frequency(undamped)
    half = mj.with_params(undamped, link_mass=undamped.params.link_mass / 2,
                          link_inertia=undamped.params.link_inertia / 2)
    assert abs(mj.hop_frequency(half) - f) < 5e-4 * f
    heavy = corner("sedan", links=True, damping=0.0)
    assert mj.hop_frequency(heavy) < 0.97 * f


def test_quarter_car_estimate(undamped):
    """sqrt((k_T + k_S MR^2) / m_W) / 2π, the motion ratio the closure's at the static state, is within 2 % of the
    hop frequency.  What the estimate leaves out is each well under 1 %: the spring's geometric stiffness (its
    preload times the motion ratio's change with travel), the wheel's lateral and camber motion (its mass and J'_W
    on the scrub and camber rates), the links' small masses."""
    c = undamped
    d = mj.static(c)
    g = c.geometry
    mr = float(closure.solve(g, d.xpos[c.ids["wheel"], 2] - g.wheel_centre[2]).motion_ratio)
    estimate = mj.quarter_car_estimate(c.params.wheel_mass, c.params.tyre_rate, g.spring_rate, mr)
    f = mj.hop_frequency(c, d)
    assert abs(estimate - f) < 0.02 * f


def test_step_response_converged_and_settles(sedan):
    """The 20 mm road step over 1 s at RK4's 100 µs step: halving the step moves the wheel centre height, the
    spring length and the tyre force by less than 0.1 % of their peak excursions; the wheel rises, the tyre
    force jumps by k_T x 20 mm at once and settles where the static balance puts it."""
    r = mj.step_response(sedan)
    half = mj.step_response(mj.with_params(sedan, timestep=sedan.params.timestep / 2))
    assert r["t"].shape == (1001,) and r["t"][-1] == pytest.approx(1.0)
    np.testing.assert_array_equal(r["t"], half["t"])
    for name in ("wheel_centre_z", "spring_length", "tyre_force"):
        peak = np.max(np.abs(r[name] - r[name][0]))
        assert peak > 0
        assert np.max(np.abs(half[name] - r[name])) < 1e-3 * peak, name
    load = mj.design_tyre_load(sedan)
    assert r["tyre_force"][0] == pytest.approx(load + sedan.params.tyre_rate * 0.02, rel=1e-6)
    assert 0 < r["travel"][-1] < 0.02
    # settled: the state at the end is the static one with the road 20 mm up
    d = mj.static(sedan)
    sedan.road += 0.02
    mj.settle(sedan, d)
    end = d.xpos[sedan.ids["wheel"], 2]
    sedan.road -= 0.02
    assert abs(r["wheel_centre_z"][-1] - end) < 1e-3 * np.max(np.abs(r["travel"]))


@pytest.mark.parametrize("name", ["sedan", "hmmwv"])
def test_hop_frequency_is_the_natural_one_however_damped(name):
    """hop_frequency is the undamped natural frequency, the same with the damper on as off (the Sedan's hop is damped
    to ζ 0.46, the HMMWV's to 0.85; a damper past critical would leave modes() no pair to read)."""
    on, off = corner(name), corner(name, damping=0.0)
    assert mj.hop_frequency(on) == pytest.approx(mj.hop_frequency(off), rel=1e-9)
    (_, zeta), = mj.modes(on, mj.static(on))
    assert 0.3 < zeta < 1.0


def test_chrono_moments_that_are_no_rigid_body_are_refused_or_balanced():
    """The HMMWV's arms (the upper's 0.03, 0.03, 0.06276 kg m^2, the lower's 0.4, 0.4, 0.8938) break the triangle
    inequality MuJoCo holds inertias to: refused naming the body, or with balance=True the smaller two raised by
    half the shortfall each, and built."""
    with pytest.raises(ValueError, match="Upper Control Arm: moments of inertia .* no rigid body"):
        mj.example_parameters("hmmwv", links=True)
    p = mj.example_parameters("hmmwv", links=True, balance=True)
    lower = p.links[1].inertia
    assert lower == pytest.approx((0.44690, 0.44690, 0.8938), abs=1e-12)
    assert max(lower) <= sum(lower) - max(lower) + 1e-15
    mj.build(geo.example("hmmwv"), p)
    assert mj.example_parameters("sedan", links=True).links[1].inertia == (0.0151, 0.0207, 0.0355)
