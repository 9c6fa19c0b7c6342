"""The fast build's error budget in the terms of a member force a user reads: on real states (the shipped Sedan,
Generic with a radius and HMMWV, both sides, over their travel, steering and loads), each of the fast
``member_loads``' forces against the strict build's, relative to the state's largest member force and to the
force itself; ``loads_system`` against its columns and its right-hand side; the pivots relative to themselves.
The bounds are the ones frontwheel.fast's docstring states."""
import math

import numpy as np
import pytest

import frontwheel as fw
import frontwheel.fast as fast
from frontwheel import closure, geometry, loads



def _stated(before, after):
    """A bound as frontwheel.fast's docstring states it: the number between two phrases."""
    text = " ".join(fast.__doc__.split())
    return float(text.split(before, 1)[1].split(after, 1)[0].split()[-1])


# frontwheel.fast's docstring: a member force within STATE of the state's largest member force (N, and N m for the
# moments), so within STATE * largest / |f| of itself; loads_system's coefficients within SYSTEM of their column's
# largest, its right-hand side within SYSTEM of its largest; the pivots within PIVOTS of themselves
STATE = _stated("15 member forces (N, the moments N m) is within", "of the largest of them")
PIVOTS = _stated("two pivots are within", "of themselves")
SYSTEM = _stated("coefficients within", "of the largest of their column")
CORNERS = {"sedan": (geometry.example("sedan"), 0.04, 8000.0), "generic": (geometry.example("generic", 0.35), 0.04, 8000.0),
           "hmmwv": (geometry.example("hmmwv"), math.radians(50), 20000.0)}


def _args(name, side, n=20000):
    """The kernels' arguments at n real states: travel ±100 mm, the steering to lock (the rack ±40 mm; the HMMWV's
    Pitman arm to its 50° limit), the tyre load to fz_max, the lateral force to ±fz, rolling resistance to 3% of
    fz, camber thrust to ±10% of fz, the wheel's weight to 600 N."""
    g, steer, fz_max = CORNERS[name]
    d = geometry.describe(g)
    rng = np.random.default_rng(1 if side > 0 else 2)
    st = closure.solve(g, rng.uniform(-0.1, 0.1, n), rng.uniform(-steer, steer, n), side, rates=False)
    ok = np.asarray(st.ok)
    assert ok.mean() > 0.95, ok.mean()
    fz = rng.uniform(0.0, fz_max, n)
    f = loads.spindle_loads(g, st, fz, rng.uniform(-1, 1, n) * fz, rolling=rng.uniform(0, 0.03, n) * fz,
                            camber_thrust=rng.uniform(-0.1, 0.1, n) * fz, wheel_weight=rng.uniform(0, 600, n))
    s = {k: np.asarray(st[k])[ok] for k in st.keys()}
    m = int(ok.sum())
    return (s["theta_L"], s["phi_L"], s["theta_oa"], s["theta_U"], s["phi_U"], s["theta_bc"], s["lam"], s["theta_K"],
            s["alpha"], s["sigma"], s["A"], s["B"], np.broadcast_to(d.c, (m, 3)), s["H"], s["I"], s["K"], s["P"],
            np.broadcast_to(d.points["q"], (m, 3)), *(f[k][ok] for k in ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r")),
            s["side"])


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("name", sorted(CORNERS))
def test_a_fast_member_force_is_within_its_budget_of_the_states_largest(name, side):
    args = _args(name, side)
    strict, quick = fw.member_loads(*args), fast.member_loads(*args)
    x, y = strict[:, :15], quick[:, :15]
    err = np.abs(y - x)
    largest = np.abs(x).max(axis=1, keepdims=True)
    assert (err <= STATE * largest).all(), (err / largest).max()
    # relative to the force itself: STATE for the state's largest, ten times that for a force a tenth of it, ...
    for share in (1.0, 0.1, 0.01):
        big = np.abs(x) >= share * largest
        assert (err[big] <= STATE / share * np.abs(x[big])).all(), share
    # and the budget is not loose by orders of magnitude: the largest error is a sizeable part of it
    assert (err / largest).max() > STATE / 10
    np.testing.assert_array_less(np.abs(quick[:, 15:] - strict[:, 15:]), PIVOTS * strict[:, 15:])


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("name", sorted(CORNERS))
def test_the_fast_loads_system_is_within_its_budget_of_its_columns_and_right_hand_side(name, side):
    args = _args(name, side, n=5000)
    strict, quick = fw.loads_system(*args), fast.loads_system(*args)
    a, b = strict[..., :15], quick[..., :15]
    column = np.abs(a).max(axis=1, keepdims=True)
    assert (np.abs(b - a) <= SYSTEM * column).all(), (np.abs(b - a) / np.where(column > 0, column, 1)).max()
    rhs = np.abs(strict[..., 15]).max(axis=1, keepdims=True)
    assert (np.abs(quick[..., 15] - strict[..., 15]) <= SYSTEM * rhs).all()
