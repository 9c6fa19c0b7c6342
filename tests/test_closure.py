"""The linkage closure on the shipped Chrono geometries: constraints held, mirror, design pose,
derivatives, the paper's definitions, failures reported per state."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import frontwheel as fw
from frontwheel import _linkage, closure, geometry as geo
from frontwheel.model import Corner

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
import closure_baseline  # noqa: E402  (an independent formulation of the same constraints)

RADIUS = {"generic": 0.35}
NAMES = sorted(geo.EXAMPLES)
# wheel travel ±80 mm; rack ±40 mm, Pitman arm ±25°
STEER = {"sedan": 0.04, "generic": 0.04, "hmmwv": math.radians(25)}


def corner(name):
    return geo.example(name, RADIUS.get(name))


def grid(name, n=9, m=7):
    return np.linspace(-0.08, 0.08, n)[:, None], np.linspace(-STEER[name], STEER[name], m)[None, :]


@pytest.mark.parametrize("travel_of", ["wheel", "ball"])
@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("name", NAMES)
def test_constraints_hold_at_every_state(name, side, travel_of):
    g = corner(name)
    d = geo.describe(g)
    t, s = grid(name)
    c = closure.solve(g, t, s, side, travel_of=travel_of)
    assert c.ok.all(), set(c.reason.ravel())
    assert c.ok.shape == (9, 7)
    assert np.abs(c.kingpin_length - d.l_B).max() <= 1e-12
    assert np.abs(c.tie_rod_length - d.l_I).max() <= 1e-12
    if travel_of == "wheel":
        assert np.abs(c.K[..., 2] - d.points["k"][2] - t).max() <= 1e-12
    else:
        assert np.abs(c.A[..., 2] - d.points["a"][2] - t).max() <= 1e-12
    assert (c.constraint == 0).all() and (c.reason == "").all()


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("name", NAMES)
def test_design_pose_gives_back_the_hardpoints(name, side):
    g = corner(name)
    c = closure.solve(g, 0.0, 0.0, side)
    o = geo.describe(g).origin
    for letter, field in (("A", "lower_ball"), ("B", "upper_ball"), ("H", "tierod_outer"), ("I", "tierod_inner"),
                          ("K", "wheel_centre"), ("P", "spring_arm")):
        np.testing.assert_allclose(c[letter] + o, getattr(g, field), rtol=0, atol=1e-14, err_msg=letter)
    np.testing.assert_allclose(c.spindle, g.spindle_axis, rtol=0, atol=1e-15)
    assert abs(c.toe_in) < 1e-13 and abs(c.camber) < 1e-13  # the data sets' design camber and toe are 0
    assert abs(c.alpha_K_from_design) < 1e-15


@pytest.mark.parametrize("name", NAMES)
def test_the_right_wheel_is_the_mirror_of_the_left(name):
    """The mirror state of (left, travel, steering) is (right, travel, -steering): the rack (or the
    Pitman linkage) moves the other way in the mirrored vehicle.  Own-frame points are equal; the odd
    angles α, α_K change sign, the even ones do not."""
    g = corner(name)
    t, s = grid(name)
    left = closure.solve(g, t, s, 1.0)
    right = closure.solve(g, t, -s, -1.0)
    for key in ("A", "B", "H", "I", "K", "E", "P", "spindle"):
        np.testing.assert_allclose(right[key], left[key], rtol=0, atol=1e-13, err_msg=key)
    for key in ("alpha", "alpha_K", "bump_steer", "camber_per_steer"):  # odd (an odd over an even, or the reverse)
        np.testing.assert_allclose(right[key], -left[key], rtol=0, atol=1e-12, err_msg=key)
    for key in ("sigma", "lam", "gamma", "theta_oa", "theta_bc", "scrub_radius", "trail", "spring_length",
                "camber_gain", "toe_in", "toe_in_gain", "steer_rate", "motion_ratio"):
        np.testing.assert_allclose(right[key], left[key], rtol=0, atol=1e-12, err_msg=key)


@pytest.mark.parametrize("travel_of", ["wheel", "ball"])
@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("name", NAMES)
def test_derivatives_agree_with_finite_differences(name, side, travel_of):
    """The rates come from the generated Jacobian; central differences of solved states check them.
    Travel rates are per wheel-centre travel; steering rates hold the solve's travel input."""
    g = corner(name)
    t, s = np.array([-0.05, 0.0, 0.04]), np.array([0.3, -0.5, 0.8]) * STEER[name]
    c = closure.solve(g, t, s, side, travel_of=travel_of)
    h_t, h_s = 1e-6, 1e-6 * STEER[name] / 0.04
    up, dn = closure.solve(g, t + h_t, s, side, travel_of=travel_of), closure.solve(g, t - h_t, s, side, travel_of=travel_of)
    per_wheel = (up.wheel_travel - dn.wheel_travel) / (2 * h_t)  # 1 in wheel mode
    for rate, key in (("camber_gain", "sigma"), ("bump_steer", "alpha"), ("toe_in_gain", "toe_in"),
                      ("spring_rate", "spring_length")):
        np.testing.assert_allclose(c[rate], (up[key] - dn[key]) / (2 * h_t) / per_wheel, rtol=1e-6, atol=1e-9,
                                   err_msg=rate)
    np.testing.assert_allclose(c.motion_ratio, -(up.spring_length - dn.spring_length) / (2 * h_t) / per_wheel,
                               rtol=1e-6, atol=1e-9)
    up, dn = closure.solve(g, t, s + h_s, side, travel_of=travel_of), closure.solve(g, t, s - h_s, side, travel_of=travel_of)
    for rate, key in (("steer_rate", "alpha"), ("camber_per_steer", "sigma")):
        np.testing.assert_allclose(c[rate], (up[key] - dn[key]) / (2 * h_s), rtol=1e-6, atol=1e-9, err_msg=rate)


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("name", NAMES)
def test_closure_angles_are_the_papers_definitions(name, side):
    """Caster and kingpin inclination of every state give back its kingpin axis through (5), (6);
    its spindle is (10) at (ε, α_K); and (11) gives back its α_K from its steer angle."""
    g = corner(name)
    t, s = grid(name, 5, 5)
    c = closure.solve(g, t, s, side)
    kp = (c.B - c.A) / np.linalg.norm(c.B - c.A, axis=-1, keepdims=True)
    m_K = fw.kingpin_frame(c.lam, fw.kingpin_theta_K(c.gamma, c.lam))
    np.testing.assert_allclose(m_K[..., 2, :], kp, rtol=0, atol=1e-15)
    s_K = np.einsum("...ij,...j->...i", m_K, c.spindle)
    np.testing.assert_allclose(s_K, fw.spindle_direction_kingpin(c.eps, c.alpha_K, side), rtol=0, atol=1e-14)
    np.testing.assert_allclose(fw.kingpin_rotation_angle(c.alpha, c.lam, c.theta_K, c.eps, side), c.alpha_K,
                               rtol=0, atol=1e-12)
    # the wheel frame (4) at (α, σ) has the spindle as its y_r
    np.testing.assert_allclose(fw.wheel_frame(c.alpha, c.sigma, side)[..., 1, :], c.spindle, rtol=0, atol=1e-15)
    # (16), (17) give back the arms' angles from the ball joints
    d = geo.describe(g)
    np.testing.assert_allclose(fw.lower_arm_angle(*np.moveaxis(c.A, -1, 0), d.theta_L, d.phi_L, d.l_L), c.theta_oa,
                               rtol=0, atol=1e-13)
    np.testing.assert_allclose(fw.upper_arm_angle(*np.moveaxis(c.B, -1, 0), *d.c, d.theta_U, d.phi_U, d.l_U), c.theta_bc,
                               rtol=0, atol=1e-13)


@pytest.mark.parametrize("name", ["sedan", "generic"])
def test_an_independent_formulation_agrees(name):
    """The same constraints written independently (bench/closure_baseline.py: hardpoints rotated about
    the arms' axes, the upright moved rigidly), solved by a plain Newton method with a finite-difference
    Jacobian: the same wheel centre and tie-rod end."""
    g = corner(name)
    corner_ = closure_baseline.Corner(g)
    o = geo.describe(g).origin
    for travel, rack in ((0.05, -0.02), (-0.07, 0.03), (0.0, 0.01)):
        x = np.zeros(3)
        for _ in range(30):
            r = np.array(corner_.residual(x, travel, rack))
            jac = np.column_stack([(np.array(corner_.residual(x + 1e-7 * e, travel, rack)) - r) / 1e-7 for e in np.eye(3)])
            x = x - np.linalg.solve(jac, r)
        _, _, h, k = corner_.points(x)
        c = closure.solve(g, travel, rack, 1.0)
        np.testing.assert_allclose(c.K + o, k, rtol=0, atol=1e-12)
        np.testing.assert_allclose(c.H + o, h, rtol=0, atol=1e-12)


def test_states_that_cannot_be_assembled_are_reported_and_the_others_kept():
    g = corner("sedan")
    rack = np.array([0.0, 0.02, 1.5, -1.5, 0.03])  # 1.5 m of rack travel: the tie rod cannot reach
    c = closure.solve(g, 0.0, rack, 1.0)
    assert c.ok.tolist() == [True, True, False, False, True]
    assert all(r.startswith("the tie rod cannot reach") and "|HI| - l_I = " in r for r in c.reason[2:4]), c.reason
    assert np.all(np.abs(c.constraint[2:4]) > 0.1) and np.all(c.constraint[[0, 1, 4]] == 0)
    assert np.isnan(c.alpha[2:4]).all() and np.isfinite(c.alpha[[0, 1, 4]]).all()
    # half a metre: the constraints can be met, but only with the upright turned right round
    half = closure.solve(g, 0.0, 0.5, 1.0)
    assert not half.ok and half.reason.startswith("over centre: the upright") and half.constraint == 0
    far = closure.solve(g, np.array([0.05, 1.5]), 0.0, 1.0)  # 1.5 m of bump
    assert far.ok.tolist() == [True, False] and far.constraint[1] != 0
    assert far.reason[1].startswith("the travel cannot be reached") and "travel target = " in far.reason[1]
    bad = closure.solve(g, np.array([0.0, np.nan, 0.01]), np.array([0.0, 0.0, np.inf]), 1.0)
    assert bad.ok.tolist() == [True, False, False]
    assert set(bad.reason[1:]) == {"the travel or steering input is not finite"}


def test_wheel_behind_the_kingpin_and_design_toe_and_camber():
    """The spindle's offset from the kingpin is signed: a wheel centre moved 30 mm back (behind the
    kingpin) and a design toe and camber are given back at the design pose."""
    from dataclasses import replace

    base = corner("sedan")
    for g in (replace(base, wheel_centre=base.wheel_centre - [0.03, 0.0, 0.0]),
              replace(base, toe_deg=2.0, camber_deg=3.0)):
        d = geo.describe(g)
        c = closure.solve(g, 0.0, 0.0, 1.0)
        assert c.ok
        np.testing.assert_allclose(c.K + d.origin, g.wheel_centre, rtol=0, atol=1e-14)
        np.testing.assert_allclose(c.spindle, g.spindle_axis, rtol=0, atol=1e-15)
        assert math.degrees(c.toe_in) == pytest.approx(g.toe_deg, abs=1e-12)
        assert math.degrees(c.camber) == pytest.approx(g.camber_deg, abs=1e-12)
    assert geo.describe(replace(base, wheel_centre=base.wheel_centre - [0.03, 0.0, 0.0])).spindle_offset < 0 \
        < geo.describe(base).spindle_offset


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_scrub_and_trail_are_along_the_wheels_axes_on_the_ground(side):
    """Measured in the wheel's heading and lateral directions on the ground, not the body's: recomputed
    here from the kingpin's ground point and the contact centre."""
    g = corner("sedan")
    c = closure.solve(g, 0.02, np.array([-0.04, 0.0, 0.04]) * side, side)
    kp = (c.B - c.A) / np.linalg.norm(c.B - c.A, axis=-1, keepdims=True)
    ground = c.A + ((c.E[:, 2] - c.A[:, 2]) / kp[:, 2])[:, None] * kp
    h = side * c.alpha  # the heading's own-frame angle
    heading, lateral = np.stack([np.cos(h), np.sin(h)], -1), np.stack([-np.sin(h), np.cos(h)], -1)
    np.testing.assert_allclose(c.trail, np.sum((ground - c.E)[:, :2] * heading, -1), rtol=0, atol=1e-13)
    np.testing.assert_allclose(c.scrub_radius, np.sum((c.E - ground)[:, :2] * lateral, -1), rtol=0, atol=1e-13)
    assert np.ptp(c.scrub_radius) < 1e-3  # about constant over ±17° of steer, as scrub in wheel axes is


def test_a_closure_can_be_copied_and_pickled():
    import copy
    import pickle

    c = closure.solve(corner("sedan"), np.array([0.0, 0.01]), 0.0, 1.0)
    for other in (copy.copy(c), copy.deepcopy(c), pickle.loads(pickle.dumps(c))):
        np.testing.assert_array_equal(other.camber, c.camber)


def test_bad_arguments():
    g = corner("sedan")
    with pytest.raises(ValueError, match="side"):
        closure.solve(g, 0.0, 0.0, 0.5)
    with pytest.raises(ValueError, match="travel_of"):
        closure.solve(g, 0.0, 0.0, 1.0, travel_of="spring")
    with pytest.raises(AttributeError, match="no closure output"):
        closure.solve(g, 0.0, 0.0, 1.0).toe


def test_sedan_sweep_signs():
    """Bump gives negative camber (the short upper arm pulls the top in); rack travel to the left
    pushes the left wheel's tie-rod end (behind the axle) outward: it steers right."""
    c = closure.solve(corner("sedan"), np.array([-0.05, 0.0, 0.05]), 0.0, 1.0)
    assert c.camber[0] > 0 > c.camber[2]
    s = closure.solve(corner("sedan"), 0.0, np.array([-0.01, 0.01]), 1.0)
    assert s.alpha[0] > 0 > s.alpha[1]


def test_every_output_says_what_it_is():
    for rates in (True, False):
        c = closure.solve(corner("sedan"), 0.01, 0.0, 1.0, rates=rates)
        assert set(c.keys()) <= set(closure.OUTPUTS), set(c.keys()) - set(closure.OUTPUTS)
    assert set(closure.solve(corner("sedan"), 0.0, 0.0, 1.0).keys()) == set(closure.OUTPUTS)
    assert "top outward" in closure.Closure.describe("camber")


def test_continuation_reaches_states_the_first_order_start_misses():
    """Generic, 260 mm of rebound with 20-30 mm of rack: Newton from the first-order start ends with the
    upright turned over centre (160°); solve() walks there from the design pose and finds the state the
    design pose's branch reaches, the upright turned 87° and 84°."""
    g = corner("generic")
    d = geo.describe(g)
    travel, steering, u = np.array([-0.26, -0.26]), np.array([0.02, 0.03]), np.array([1.0, 1.0])
    q0 = _linkage._first_guess(Corner(g), travel, steering, u, "wheel")
    i, _ = closure.inner_joint(g, steering, u)
    solver = _linkage._Solver("wheel", _linkage._geometry_args(d), d.l_I, closure.TOLERANCE, closure.MAX_ITERATIONS)
    q, r, _, _ = solver.newton(q0, i, d.points["k"][2] + travel, u)
    turned = np.abs(np.remainder(q - [d.theta_oa, d.theta_bc, d.alpha_K] + np.pi, 2 * np.pi) - np.pi)
    assert np.all(np.abs(r) <= 1e-12) and np.all(turned.max(axis=-1) > np.pi / 2)  # the first attempt: over centre
    c = closure.solve(g, travel, steering, 1.0)
    assert c.ok.all(), c.reason
    np.testing.assert_allclose(np.degrees(c.alpha_K_from_design), [-87.26, -83.87], atol=0.01)
    assert np.all(np.abs(c.kingpin_length - d.l_B) <= 1e-12) and np.all(np.abs(c.tie_rod_length - d.l_I) <= 1e-12)
    one = closure.solve(g, travel[1], steering[1], 1.0)  # the same for a single state (scalar inputs)
    assert one.ok and one.camber == c.camber[1]


def assert_same_bits(one, other, shape):
    """Every field of two Closures the same: floats bit for bit (NaN payloads and signed zeros included)."""
    assert set(other.keys()) == set(one.keys())
    for name in one.keys():
        a, b = np.asarray(one[name]), np.asarray(other[name])
        assert a.shape == b.shape == shape + a.shape[len(shape):], name
        assert a.dtype == b.dtype, name
        if a.dtype.kind == "f":
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
        else:
            assert np.array_equal(a, b), name


@pytest.mark.parametrize("jobs", [2, 3])
@pytest.mark.parametrize("travel_of, rates, mixed", [("wheel", True, False), ("ball", False, True)])
def test_threads_give_the_same_result_bit_for_bit(jobs, travel_of, rates, mixed, monkeypatch):
    """jobs > 1 splits the states into blocks solved on threads (PARALLEL_MIN and BLOCK made small here:
    several blocks per thread); every field, ok and reason included, is the one-thread result, in the
    inputs' shape, with states that do not assemble among them; both travel inputs, with and without the
    rates, one side or both sides mixed within the blocks, non-finite inputs among them.  And each state is
    its own scalar solve's."""
    g = geo.example("sedan")
    travel = np.linspace(-0.3, 0.3, 41)[:, None] + np.zeros((1, 23))
    travel[3, 4], travel[20, 7] = np.nan, np.inf
    rack = np.linspace(-0.06, 0.06, 23)[None, :]
    side = np.where((np.arange(41)[:, None] + np.arange(23)) % 3 == 0, 1.0, -1.0) if mixed else -1.0
    one = closure.solve(g, travel, rack, side, travel_of=travel_of, rates=rates, jobs=1)
    monkeypatch.setattr(closure, "PARALLEL_MIN", 40)
    monkeypatch.setattr(closure, "BLOCK", 97)
    split = closure.solve(g, travel, rack, side, travel_of=travel_of, rates=rates, jobs=jobs)
    assert 50 < np.count_nonzero(~one.ok) < one.ok.size
    assert_same_bits(one, split, (41, 23))
    for k in ((0, 0), (3, 4), (20, 7), (25, 11), (40, 22)):
        alone = closure.solve(g, travel[k], rack[0, k[1]], np.broadcast_to(side, travel.shape)[k],
                              travel_of=travel_of, rates=rates)
        for name in one.keys():
            a, b = np.asarray(np.asarray(one[name])[k]), np.asarray(alone[name])
            assert (a.view(np.uint64) == b.view(np.uint64)).all() if a.dtype.kind == "f" else a == b, (name, k)


@pytest.mark.parametrize("jobs", [1, 2])
def test_inputs_in_any_memory_layout_give_the_contiguous_inputs_result(jobs, monkeypatch):
    """Each thread takes its blocks' states from the broadcast inputs where they lie (without flattening
    them whole first): transposed, reversed and broadcast 3-D inputs, with blocks that start and end inside
    rows at every level, give bit for bit the result of contiguous copies of the same inputs."""
    g = geo.example("sedan")
    monkeypatch.setattr(closure, "PARALLEL_MIN", 30)
    monkeypatch.setattr(closure, "BLOCK", 37)
    travel = np.linspace(-0.1, 0.1, 5)[:, None, None]  # (5, 1, 1): broadcast along two axes
    rack = np.linspace(-0.05, 0.05, 7 * 6).reshape(6, 7).T[::-1]  # (7, 6): transposed and reversed
    side = np.where(np.arange(6) % 2 == 0, 1.0, -1.0)[::-1]  # (6,), negative stride
    shape = (5, 7, 6)
    layouts = closure.solve(g, travel, rack, side, jobs=jobs)
    copies = closure.solve(g, *(np.ascontiguousarray(np.broadcast_to(a, shape)) for a in (travel, rack, side)), jobs=1)
    assert layouts.ok.any()
    assert_same_bits(copies, layouts, shape)


@pytest.mark.parametrize("bad", [0, -1, 1.5, True, "2"])
def test_jobs_must_be_a_positive_whole_number(bad):
    with pytest.raises(ValueError, match="jobs"):
        closure.solve(geo.example("sedan"), 0.0, 0.0, 1.0, jobs=bad)


def test_default_jobs_is_the_cores_this_process_may_use():
    import os

    assert closure.default_jobs() == len(os.sched_getaffinity(0))


def test_the_runtime_reads_the_columns_the_outputs_kernel_writes():
    """closure_outputs' (39,) columns are named in derive (OUTPUT_POINTS, OUTPUT_SCALARS) and read by name in
    the runtime (its own copy: src/ does not import derive); the two lists are one, and the kernel's width is
    theirs.  The values by name: test_constraints_hold_at_every_state and the others read them."""
    from derive.model import closure as model

    assert _linkage._KERNEL_POINTS == model.OUTPUT_POINTS
    assert _linkage._KERNEL_SCALARS == model.OUTPUT_SCALARS
    assert fw.closure_outputs.signature.endswith(f"->({3 * len(model.OUTPUT_POINTS) + len(model.OUTPUT_SCALARS)})")


def test_outputs_are_views_of_one_block_each_a_contiguous_run():
    """A solve's float outputs live in one (field, state) array: each scalar field is contiguous in the inputs'
    shape, each point and vector a (..., 3) view, the same as a solve of its states one at a time."""
    travel, rack = np.linspace(-0.05, 0.05, 7)[:, None], np.linspace(-0.02, 0.02, 5)
    c = closure.solve(geo.example("sedan"), travel, rack, 1.0)
    assert c.camber.shape == (7, 5) and c.camber.flags.c_contiguous
    assert c.K.shape == (7, 5, 3) and c.dq_dtravel.shape == (7, 5, 3)

    def root(a):
        while a.base is not None:
            a = a.base
        return a

    assert root(c.camber) is root(c.K) is root(c.dq_dtravel)
    one = closure.solve(geo.example("sedan"), travel[3, 0], rack[2], 1.0)
    for name in ("K", "spindle", "dq_dtravel", "camber", "theta_bc", "I"):
        np.testing.assert_array_equal(c[name][3, 2], one[name], err_msg=name)


@pytest.mark.parametrize("name", sorted(geo.EXAMPLES))
@pytest.mark.parametrize("travel_of", ["wheel", "ball"])
def test_absurd_inputs_are_states_beyond_the_corners_reach_and_no_warning(name, travel_of):
    """Inputs up to a double's largest: no RuntimeWarning escapes (the CLI hid them); a state beyond the corner's
    reach (the wheel centre or the ball joint cannot be that high, the tie rod cannot reach the inner joint, a
    Pitman arm turned more than a full turn) is not ok, says so, and is not solved; the others are as alone."""
    import warnings

    g = corner(name)
    big = np.array([0.0, 0.02, -0.02, 0.5, 3.0, -10.0, 1e3, 1e10, 1e100, 1e300, -1.7e308, 1.7e308, 5e-324])
    t, s = np.meshgrid(big, big, indexing="ij")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for side in (1.0, -1.0):
            c = closure.solve(g, t, s, side, travel_of=travel_of)
            fields = {k: np.asarray(c[k]) for k in c.keys()}
            far = (np.abs(t) >= 10.0) | (np.abs(s) >= 10.0)
            assert not fields["ok"][far].any() and fields["ok"][:3, :3].all()
            assert all(("beyond" in r) for r in fields["reason"][far]), set(fields["reason"][far])
            np.testing.assert_array_equal(fields["wheel_travel"][:3, :3],
                                          closure.solve(g, t[:3, :3], s[:3, :3], side, travel_of=travel_of).wheel_travel)


def test_the_solver_s_arguments_are_checked():
    g = corner("sedan")
    for kw, message in ((dict(tolerance=0.0), "tolerance"), (dict(tolerance=-1.0), "tolerance"),
                        (dict(tolerance=np.nan), "tolerance"), (dict(max_iterations=0), "max_iterations"),
                        (dict(max_iterations=2.5), "max_iterations"), (dict(max_iterations=10**5), "max_iterations"),
                        (dict(max_iterations=True), "max_iterations")):
        with pytest.raises(ValueError, match=message):
            closure.solve(g, 0.01, 0.0, 1.0, **kw)
