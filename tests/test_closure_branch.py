"""A state's result depends on that state alone, and an ok state is on the design pose's assembly branch,
reached from it without a dead point: checked against a plain path-following solver written here."""
import math
from dataclasses import replace

import numpy as np
import pytest

import frontwheel as fw
from frontwheel import _linkage, closure, geometry as geo

RADIUS = {"generic": 0.35}
STEER = {"sedan": 0.04, "generic": 0.04, "hmmwv": math.radians(25)}


def corner(name):
    return geo.example(name, RADIUS.get(name))


def assert_same_states(whole, part, idx):
    for key in whole.keys():
        np.testing.assert_array_equal(np.asarray(part[key]), np.asarray(whole[key])[idx], err_msg=key)


@pytest.mark.parametrize("travel_of", ["wheel", "ball"])
@pytest.mark.parametrize("name", sorted(geo.EXAMPLES))
def test_a_state_is_the_same_whatever_else_is_in_the_call(name, travel_of):
    """In the stroke and far outside it (so that the continuation and the failures are exercised), both
    sides: the grid at once, random subsets in random order, and single states, bit for bit."""
    g = corner(name)
    t, s, u = np.meshgrid(np.linspace(-0.3, 0.3, 9), np.linspace(-3, 3, 7) * STEER[name], [1.0, -1.0], indexing="ij")
    t, s, u = t.ravel(), s.ravel(), u.ravel()
    whole = closure.solve(g, t, s, u, travel_of=travel_of)
    assert 0 < whole.ok.sum() < t.size  # some states fail, some continue
    rng = np.random.default_rng(9)
    for _ in range(3):
        idx = rng.permutation(t.size)[:rng.integers(2, t.size)]
        assert_same_states(whole, closure.solve(g, t[idx], s[idx], u[idx], travel_of=travel_of), idx)
    for k in rng.permutation(t.size)[:12]:
        assert_same_states(whole, closure.solve(g, t[k], s[k], u[k], travel_of=travel_of), k)


def test_a_degenerate_state_is_the_same_alone_and_in_a_batch():
    """Design camber 90° (the spindle vertical): the design pose's steer was -137.1° alone and -166.0°
    beside other states, whose iterations it then shared.  frontwheel.geometry refuses such a corner
    now (no real one has it); it is set past the check here, since the closure's results must not
    depend on the batch even for a geometry it is not meant for."""
    g = corner("sedan")
    object.__setattr__(g, "camber_deg", 90.0)
    t, s = np.array([0.0, 0.05, -0.05, 0.3]), np.array([0.0, 0.02, -0.03, 0.1])
    with np.errstate(all="ignore"):
        whole = closure.solve(g, t, s, 1.0)
        for k in range(t.size):
            assert_same_states(whole, closure.solve(g, t[k], s[k], 1.0), k)


def residual_jacobian(g, q, steering, target, u, travel_of):
    """The residuals and a central-difference Jacobian of the generated residual kernels."""
    d = geo.describe(g)
    res_k = fw.closure_residual_wheel if travel_of == "wheel" else fw.closure_residual_ball
    i, _ = closure.inner_joint(g, steering, u)
    res = lambda q: res_k(q[..., 0], q[..., 1], q[..., 2], *_linkage._geometry_args(d), i, d.l_I, target, u)  # noqa: E731
    jac = np.stack([(res(q + 1e-6 * e) - res(q - 1e-6 * e)) / 2e-6 for e in np.eye(3)], axis=-1)
    return res(q), jac


def follow(g, travel, steering, u, travel_of, steps=300):
    """Path-following from the design pose along the straight line to each state, in small steps, Newton
    with the central-difference Jacobian: the state's solution on the design pose's branch, and whether
    the branch reaches it (every step converged, without a jump or a change of the determinant's sign)."""
    d = geo.describe(g)
    travel, steering, u = (np.array(a, dtype=float) for a in np.broadcast_arrays(travel, steering, u))
    base = d.points["k"][2] if travel_of == "wheel" else d.points["a"][2]
    q = np.stack([np.full(travel.shape, d.theta_oa), np.full(travel.shape, d.theta_bc), u * d.alpha_K], -1)
    design = q.copy()
    sign0 = np.sign(np.linalg.det(residual_jacobian(g, q, 0 * steering, base + 0 * travel, u, travel_of)[1]))
    alive = np.ones(travel.shape, dtype=bool)
    with np.errstate(all="ignore"):
        for f in np.arange(1, steps + 1) / steps:
            qn = q.copy()
            for _ in range(6):
                r, jac = residual_jacobian(g, qn, f * steering, base + f * travel, u, travel_of)
                qn = qn - np.linalg.solve(np.where(alive[..., None, None], jac, np.eye(3)), r[..., None])[..., 0]
            r, jac = residual_jacobian(g, qn, f * steering, base + f * travel, u, travel_of)
            alive &= (np.all(np.abs(r) <= 1e-12, axis=-1) & (np.sign(np.linalg.det(jac)) == sign0)
                      & (np.abs(qn - q).max(axis=-1) < 0.1))
            q = np.where(alive[..., None], qn, q)
    return alive, q, np.abs(q - design).max(axis=-1)


def test_a_state_past_a_dead_point_is_the_other_assembly_branch():
    """HMMWV, the ball joint 310 mm up, the Pitman arm from -90° to -70°: -86° to -84° came back ok on the
    other branch (wheel travel 268 -> 239 mm, camber 10.5° -> 22.7° between -83° and -84°).  Every ok state
    now has the design pose's sign of the determinant and is the path-followed solution; the wheel travel
    and camber are continuous along the ok states."""
    g = corner("hmmwv")
    pitman = np.radians(np.arange(-90.0, -69.5, 1.0))
    for side in (1.0, -1.0):
        c = closure.solve(g, 0.310, pitman, side, travel_of="ball")
        alive, q, turned = follow(g, 0.310, pitman, side, "ball")
        np.testing.assert_array_equal(c.ok, alive & (turned <= np.pi / 2))
        np.testing.assert_allclose(np.stack([c.theta_oa, c.theta_bc, c.alpha_K], -1)[c.ok], q[c.ok], rtol=0, atol=1e-9)
        assert np.all(np.abs(np.diff(c.wheel_travel[c.ok])) < 0.01) and np.all(np.abs(np.diff(c.camber[c.ok])) < 0.05)
    # HMMWV, 200 mm of rebound, the Pitman arm at -24° and -18°: the branch ends at a dead point 91% of the way
    # (the upper arm at its reach); the closure is met there only on the other branch
    d = geo.describe(g)
    c = closure.solve(g, -0.2, np.radians([-24.0, -18.0]), 1.0)
    assert not c.ok.any() and all(r.startswith("other assembly branch") for r in c.reason), c.reason
    assert np.all(c.constraint == 0) and np.isnan(c.camber).all()
    frac = np.linspace(0.0, 1.0, 101)[:, None]
    path = closure.solve(g, -0.2 * frac, np.radians([-24.0, -18.0]) * frac, 1.0)
    assert path.ok[:91].all() and not path.ok[93:].any()
    i, _ = closure.inner_joint(g, path.steering[:91], 1.0)
    jac = _linkage._jacobian(d, np.stack([path.theta_oa, path.theta_bc, path.alpha_K], -1)[:91], i, path.target[:91], 1.0)
    det = np.linalg.det(jac)
    assert np.all(det < 0) and np.all(np.abs(det[-1]) < 0.2 * np.abs(det[0]))  # towards the dead point


@pytest.mark.parametrize("name", sorted(geo.EXAMPLES))
def test_ok_is_exactly_what_the_design_branch_reaches(name):
    """Beyond the stroke (travel ±300 mm, steering to 4x the tests' range), both modes: a state is ok if
    and only if path-following from the design pose reaches it within 90° of every angle, with the same
    solution; among them Generic at 260 mm of rebound (once 'over centre ... 161.7°', where the branch has
    turned 87.3°) and Sedan at 240 mm of bump with -200 mm of rack (once ok past two dead points)."""
    g = corner(name)
    t, s = np.meshgrid(np.linspace(-0.3, 0.3, 11), np.linspace(-4, 4, 9) * STEER[name], indexing="ij")
    extra = {"generic": ([-0.26, -0.26], [0.02, 0.03]), "sedan": ([0.24], [-0.2]), "hmmwv": ([], [])}[name]
    t, s = np.concatenate([t.ravel(), extra[0]]), np.concatenate([s.ravel(), extra[1]])
    for travel_of in ("wheel", "ball"):
        c = closure.solve(g, t, s, 1.0, travel_of=travel_of)
        alive, q, turned = follow(g, t, s, 1.0, travel_of)
        valid = alive & (turned <= np.pi / 2)
        np.testing.assert_array_equal(c.ok, valid, err_msg=str(list(zip(t[c.ok != valid], s[c.ok != valid]))))
        np.testing.assert_allclose(np.stack([c.theta_oa, c.theta_bc, c.alpha_K], -1)[valid], q[valid], rtol=0,
                                   atol=1e-9)
        over = [r for r, a, tu in zip(c.reason, alive, turned) if a and tu > np.pi / 2]
        assert all(r.startswith("over centre") for r in over)
