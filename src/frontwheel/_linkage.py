"""The closure's solver: the linkage of one corner solved for a block of states, by the generated Newton kernels
and a continuation from the design pose (what :func:`frontwheel.closure.solve` runs on each block, on its
threads, and a :class:`frontwheel.model.Corner` once, at its own design pose, when it is built).

It reads the corner's hardpoints, its paper description, its spring and its design poses (:func:`design_poses`,
computed once, when the Corner is built) from the object it is given, and imports nothing of the model or the
closure's API: closure.py, above the model, takes a corner or a geometry and threads and blocks the states;
the conventions, the outputs and the rules a state's result follows are in closure.py's docstring.
"""
from __future__ import annotations

import math

import numpy as np

import frontwheel as fw
from frontwheel.hardpoints import PitmanSteering

TOLERANCE = 1e-12  # m: every constraint (kingpin length, tie-rod length, travel) within this
MAX_ITERATIONS = 25
FIRST_ORDER_TRUST = 0.15  # rad: a first attempt kept only if no unknown ends farther than this from its start
# the continuation, for the states the first-order start does not reach: fractions of the way from the
# design pose to the state's inputs
CONTINUATION_MAX = 1 / 8  # the largest step
CONTINUATION_MIN = 1 / 2**14  # a step halved below this: the branch of the design pose ends (a dead point)
CONTINUATION_ITERATIONS = 8  # Newton iterations per step
CONTINUATION_JUMP = 0.25  # rad: the most any unknown may move in one step (so as not to jump branches) ...
CONTINUATION_CORRECTION = 0.02  # rad: ... and the most Newton may move it from the step's prediction
STEP_SMALL = 1e-6  # rad: once no state's Newton step is larger, check whether the constraints are met
PITMAN_TURN = 2 * math.pi  # rad: a Pitman arm's angle beyond a full turn is outside the domain
MAX_SOLVER_ITERATIONS = 10_000  # the most the solver kernel takes
_CONSTRAINTS = ("travel target", "kingpin length |AB| - l_B", "tie-rod length |HI| - l_I")
_REASONS = ("the travel cannot be reached (an arm would pass over centre)",
            "the arms cannot hold the kingpin's length (the ball joints are out of reach)",
            "the tie rod cannot reach the knuckle arm (too short or too long for this travel and steering)")


def _geometry_args(d):
    return (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_B, d.l_J, d.l_K, d.eps, d.spindle_offset,
            d.l_G, d.l_GH, d.phi_kh)


def _wheel_args(d):
    return (d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_J, d.l_K, d.eps, d.spindle_offset)


def _own(v, u):
    """A vector of the left corner's frame in the side's own frame (the right corner mirrors y)."""
    out = np.array(v, dtype=np.float64, copy=True)
    out[..., 1] *= u
    return out


def inner_joint(corner, steering, u, rate=True):
    """The inner tie-rod joint I of each state of the corner (paper xyz of the side) and its rate with respect to
    the steering input (None with ``rate=False``)."""
    i0, linkage = corner.paper.points["i"], corner.steering
    steering = np.asarray(steering, dtype=np.float64)
    u = np.asarray(u, dtype=np.float64)
    if isinstance(linkage, PitmanSteering):
        move = linkage.link_translation(steering)
        return i0 + _own(move, u), (_own(linkage.link_rate(steering), u) if rate else None)
    # the rack moves I along y: I = I0 + (0, u s, 0), written in place (to the bit the sum I0 + move: x and z
    # plus a zero, y plus -0.0 before its move)
    shape = np.broadcast_shapes(steering.shape, u.shape)
    i = np.empty(shape + (3,))
    for j, zero in enumerate((0.0, -0.0, 0.0)):  # a column at a time (see _max_abs)
        i[..., j] = i0[j] + zero
    np.add(i[..., 1], steering * u, out=i[..., 1])
    if not rate:
        return i, None
    di = np.zeros(shape + (3,))
    di[..., 1] = u
    return i, di


class Layout:
    """Where a solve keeps its float outputs: one (width, ...) array, a row (or three, for a point or a
    vector) each, so that every output is written and read as contiguous streams (the states of a block are
    contiguous in each row); the kernel closure_outputs writes its own in place, first.  The rows before
    ``masked`` are NaN for a state that did not assemble; the inputs and the constraint after it are kept."""

    def __init__(self, spring, rates):
        cols = [(name, 3) for name in _KERNEL_POINTS] + [(name, 1) for name in _KERNEL_SCALARS]
        self.kernel = slice(0, sum(w for _, w in cols))  # closure_outputs' own
        cols += [("q", 3), ("I", 3)] + [(name, 1) for name in _PER_STATE]
        cols += [("spring_deflection", 1)] if spring else []
        cols += [(name, 1) for name in _RATE_SCALARS] + [(name, 3) for name in _RATE_VECTORS] if rates else []
        self.masked = sum(w for _, w in cols)
        cols += [(name, 1) for name in ("steering", "side", "target", "constraint")]
        self.index, k = {}, 0
        for name, w in cols:
            self.index[name] = k if w == 1 else slice(k, k + w)
            k += w
        self.width = k

    def views(self, out):
        """The outputs by name, each a view of ``out`` (width, ...): (...) or, for a point, (..., 3)."""
        last = tuple(range(1, out.ndim)) + (0,)  # a point's rows (3, ...) as (..., 3): np.moveaxis, but cheaper
        return {name: out[k, ...] if isinstance(k, int) else out[k].transpose(last) for name, k in self.index.items()}

    def fields(self, out, ok, reason, shape):
        """Every output of a solve by name: out (width, n), ok and reason (n,), for inputs of ``shape``."""
        out, ok, reason = out.reshape((self.width,) + shape), ok.reshape(shape), reason.reshape(shape)
        v = self.views(out)
        q = v.pop("q")
        v.update(theta_oa=q[..., 0], theta_bc=q[..., 1], alpha_K=q[..., 2], camber=v["sigma"], caster=v["gamma"],
                 kpi=v["lam"], ok=ok, reason=reason)
        return v


def design_poses(corner):
    """Each side's (u = +1, -1) design pose for each travel input ("wheel", "ball"), what every solve of the corner
    starts from: {travel_of: (branch, first)}, branch[side] the design pose's unknowns (3,), its assembly branch (the
    sign of the Jacobian's determinant) and the signs of the arms' and the upright's own terms ∂|AB|/∂θ_bc,
    ∂|HI|/∂α_K (2,) (the Jacobian is lower triangular but for its first row); first[side] the design pose's
    unknowns and their first-order rates, dq/d travel and dq/d steering (3,) each.  Every array read-only."""
    d, out = corner.paper, {}
    first = {side: _first_orders(corner, side) for side in (1.0, -1.0)}
    for travel_of in ("wheel", "ball"):
        check = _Solver(travel_of, _geometry_args(d), d.l_I, TOLERANCE, MAX_ITERATIONS).check
        base = np.array(_base(d, travel_of))
        branch = {}
        for side in (1.0, -1.0):
            design = np.array([d.theta_oa, d.theta_bc, side * d.alpha_K])
            signs = check(design, inner_joint(corner, 0.0, np.array(side), rate=False)[0], base, np.array(side))[3:]
            branch[side] = _frozen((design, np.sign(signs[0]), np.sign(signs[1:])))
        out[travel_of] = (branch, {side: _frozen(first[side][travel_of]) for side in (1.0, -1.0)})
    return out


def _frozen(arrays):
    for a in arrays:
        a.setflags(write=False)
    return arrays


def _base(d, travel_of):
    """The height (z) the travel is measured from: the wheel centre's at the design pose, or the ball joint's."""
    return d.points["k"][2] if travel_of == "wheel" else d.points["a"][2]


def assembles(corner):
    """Whether the corner assembles at its own design pose (no travel, no steering, the left side): the closure
    solved there, on one block of one state; and the reason if it does not ('' if it does)."""
    setup, layout = Setup(corner, "wheel", TOLERANCE, MAX_ITERATIONS), Layout(False, False)
    out, ok, reason = np.empty((layout.width, 1)), np.empty(1, dtype=bool), np.empty(1, dtype=object)
    one = np.zeros(1)
    solve_block(setup, one, one, one + 1.0, layout, out, ok, reason, False)
    return bool(ok[0]), reason[0]


class Setup:
    """What every block of a solve shares: the corner, its description, the Newton solver, the corner's reach, and
    per side (u = +1, -1) the design pose, its assembly branch and its first-order rates (the corner's own, from
    :func:`design_poses`)."""

    def __init__(self, corner, travel_of, tolerance, max_iterations):
        d = corner.paper
        self.corner, self.d, self.travel_of, self.tolerance = corner, d, travel_of, tolerance
        self.base = _base(d, travel_of)
        self.solver = _Solver(travel_of, _geometry_args(d), d.l_I, tolerance, max_iterations)
        # the corner's reach: |A| = l_L from O whatever the linkage does, K and H at fixed distances from A, I at
        # l_I from H; a state beyond it cannot assemble and is not solved
        a = d.points["a"]
        self.reach = d.l_L + (float(np.linalg.norm(d.points["k"] - a)) if travel_of == "wheel" else 0.0)
        self.reach_of = "wheel centre" if travel_of == "wheel" else "lower ball joint"
        self.reach_i = d.l_L + float(np.linalg.norm(d.points["h"] - a)) + d.l_I
        self.pitman = isinstance(corner.steering, PitmanSteering)
        self.branch, self.first = corner.design[travel_of]

    def beyond(self, travel, steering, u):
        """The states beyond the corner's reach: their travel target farther from O than the wheel centre (or the
        ball joint) can be; their rack travel putting the inner joint I out of the tie rod's reach at any travel
        (or a Pitman arm turned more than PITMAN_TURN); and by how much (m; 0 for a Pitman angle)."""
        with np.errstate(invalid="ignore", over="ignore"):
            over_t = np.abs(self.base + travel) - self.reach
            if self.pitman:
                far_s, over_s = np.abs(steering) > PITMAN_TURN, np.zeros(travel.shape)
            else:  # |I| = |I0 + (0, u s, 0)| > reach_i, without squaring s
                i0 = self.d.points["i"]
                across = math.sqrt(max(self.reach_i ** 2 - i0[0] ** 2 - i0[2] ** 2, 0.0))
                along = np.abs(i0[1] + u * steering)
                far_s = along > across
                over_s = np.hypot(np.hypot(i0[0], i0[2]), along) - self.reach_i
        far_t = over_t > 0
        return far_t, far_s & ~far_t, np.where(far_t, over_t, np.where(far_s, over_s, 0.0))

    def per_side(self, u):
        """The design pose (n, 3), the determinant's sign (n,) and the two terms' signs (n, 2) of each state
        (read-only views where every state is of one side)."""
        left = u > 0
        if left.all() or not left.any():
            return [np.broadcast_to(a, u.shape + np.shape(a)) for a in self.branch[1.0 if left.all() else -1.0]]
        return [np.where(left[:, None] if np.ndim(a) else left, a, b) for a, b in zip(self.branch[1.0], self.branch[-1.0])]


def solve_block(setup, travel, steering, u, layout, out, ok, reason, rates):
    """solve() on one thread, for one block of states: travel, steering and u (n,), broadcast and checked.
    Writes the outputs into out (layout.width, n), ok and reason (n,)."""
    corner, d, solver, travel_of, tolerance = setup.corner, setup.d, setup.solver, setup.travel_of, setup.tolerance
    travel_in, steering_in = travel, steering
    bad_input = ~(np.isfinite(travel) & np.isfinite(steering))
    far_travel, far_steering, excess = setup.beyond(travel, steering, u)
    skip = bad_input | far_travel | far_steering
    if np.any(skip):  # solved at the design pose, reported as not assembled
        travel, steering = np.where(skip, 0.0, travel), np.where(skip, 0.0, steering)
    i, i_rate = inner_joint(corner, steering, u, rate=rates)
    base = setup.base
    target = base + travel
    n = travel.size
    design, sign0, terms0 = setup.per_side(u)
    # 1. Newton from the design pose moved to first order in the inputs
    q, r, singular, branch, met, good, q_guess = first_order_newton(setup, travel, steering, u, i)
    good &= ~skip
    # 2. Every other state: continuation from the design pose along the straight line to its inputs, in
    #    steps each state chooses for itself, staying on the design pose's branch
    retry = np.flatnonzero(~good & ~skip)
    status = np.zeros(n, dtype=np.int8)  # 0 ok, 1 not converged, 2 other branch, 3 over centre, 4 beyond a dead point
    reached = np.ones(n)  # how far along the path from the design pose the branch was followed
    if retry.size:
        qc, sc, rc, singc, stc = _continue(corner, solver, design[retry], sign0[retry], travel[retry],
                                           steering[retry], u[retry], base, q[retry], met[retry], np.sign(branch[retry, 0]),
                                           q_guess[retry])
        q[retry], r[retry], singular[retry], status[retry], reached[retry] = qc, rc, singc, stc, sc
        met[retry] = _met(rc, tolerance)
    status[skip] = 1
    worst, err = np.zeros(n, dtype=np.intp), np.zeros(n)  # the largest residual, of the states not met
    unmet = np.flatnonzero(~met)
    worst[unmet] = np.argmax(np.abs(r[unmet]), axis=-1)
    err[unmet] = r[unmet, worst[unmet]]
    np.equal(status, 0, out=ok)
    reason[...] = ""
    names = ("the lower arm", "the upper arm", "the upright about the kingpin")
    for k in np.flatnonzero(~ok):
        turned = np.abs(q[k] - design[k])
        where = f"{100 * reached[k]:.0f}% of the way from the design pose"
        if bad_input[k]:
            reason[k] = "the travel or steering input is not finite"
        elif far_travel[k]:
            reason[k] = (f"the travel cannot be reached (beyond the corner's reach: the {setup.reach_of} is never more "
                         f"than {setup.reach:.4g} m from O): travel target = {excess[k]:.3g} m beyond it")
        elif far_steering[k] and setup.pitman:
            reason[k] = (f"the steering is beyond the domain: the Pitman arm's angle {steering_in[k]:.4g} rad is more "
                         f"than a full turn")
        elif far_steering[k]:
            reason[k] = (f"the tie rod cannot reach the knuckle arm (beyond the corner's reach at any travel: the inner "
                         f"joint is {excess[k] + setup.reach_i:.4g} m from O, and the lower arm, the knuckle arm and the "
                         f"tie rod reach {setup.reach_i:.4g} m): tie-rod length |HI| - l_I = {excess[k]:.3g} m at least")
        elif status[k] == 3 or (status[k] == 4 and turned.max() > np.pi / 2):
            j = int(np.argmax(turned))
            reason[k] = (f"over centre: {names[j]} turned {np.degrees(turned[j]):.1f}° from the design pose "
                         f"(more than 90°)" + (f", past a dead point {where}" if status[k] == 4 else ""))
        elif status[k] == 2:
            reason[k] = (f"other assembly branch: the closure is met only with the Jacobian's determinant of the "
                         f"opposite sign to the design pose's, past a dead point {where}")
        elif status[k] == 4:
            reason[k] = (f"beyond a dead point {where}: the closure is met there, but not on a path from the "
                         f"design pose without one")
        else:
            why = _REASONS[worst[k]]
            if singular[k]:
                why += "; the Jacobian became singular (a dead point)"
            if reached[k] < 1:
                why += f"; the branch of the design pose ends at a dead point {where}"
            reason[k] = f"{why}: {_CONSTRAINTS[worst[k]]} = {err[k]:.3g} m"
    q[~ok] = np.nan
    with np.errstate(invalid="ignore", divide="ignore"):  # the states that did not assemble are NaN throughout
        v = _outputs(corner, q, i, target, u, layout, out)
        if rates:
            for name, x in _rates(d, q, i, i_rate, u, v, travel_of).items():
                v[name][...] = x
    v["steering"][...] = np.where(bad_input, np.nan, steering_in)
    v["constraint"][...] = np.where(met | bad_input, 0.0, err)
    if np.any(far_travel | far_steering):  # how far beyond the reach, its travel target as asked
        v["constraint"][...] = np.where(far_travel | far_steering, excess, v["constraint"])
        v["target"][...] = np.where(far_travel, base + np.where(far_travel, travel_in, 0.0), v["target"])
    if not ok.all():  # one NaN for a state that did not assemble (its sign bit would otherwise depend on the
        out[:layout.masked, ~ok] = np.nan  # kernels' path through the block it was solved in)


def first_order_newton(setup, travel, steering, u, i):
    """Step 1 of solve_block: Newton from the design pose moved to first order in the inputs, (q, r, singular,
    branch, met, good, the start) for travel, steering and u (n,) with the inner joints i (n, 3); ``good``: the
    states it solved, converged on the design pose's assembly branch (the same sign of the Jacobian's determinant
    and of its two terms), near the first-order start and not turned over centre.  (Far from the start, or with
    the arms or the upright alone on another branch, a solution may be on a part of the closure that does not
    connect with the design pose even with the determinant's sign kept, as past two dead points: solve_block's
    continuation decides those.)"""
    design, sign0, terms0 = setup.per_side(u)
    q_guess = _first_guess(setup.corner, travel, steering, u, setup.travel_of, setup.first)
    q, r, singular, branch = setup.solver.newton(q_guess, i, setup.base + travel, u)
    met = _met(r, setup.tolerance)
    q, turn = _nearest_turn(q, design, with_turn=True)
    good = (met & (np.sign(branch[:, 0]) == sign0) & (np.sign(branch[:, 1]) == terms0[:, 0])
            & (np.sign(branch[:, 2]) == terms0[:, 1]) & (_max_abs(q, q_guess) <= FIRST_ORDER_TRUST)
            & (turn <= np.pi / 2))
    return q, r, singular, branch, met, good, q_guess


class _Solver:
    """Newton's method on every state at once, each state stopping on its own (the generated kernel
    closure_newton_*: a state's iterates, and so its result, do not depend on the other states of the call)."""

    def __init__(self, travel_of, geo, l_I, tolerance, max_iterations):
        self.newton_k = fw.closure_newton_wheel if travel_of == "wheel" else fw.closure_newton_ball
        self.check_k = fw.closure_check_wheel if travel_of == "wheel" else fw.closure_check_ball
        self.geo, self.l_I, self.tolerance, self.max_iterations = geo, l_I, tolerance, max_iterations

    def _args(self, q, i, target, u):
        return (q[..., 0], q[..., 1], q[..., 2], *self.geo, i, self.l_I, target, u)

    def check(self, q, i, target, u):
        """(..., 6): the residuals (3) and the assembly branch (det J, J_11, J_22) of states q."""
        return self.check_k(*self._args(q, i, target, u))

    def newton(self, q, i, target, u, max_iterations=None):
        """q (n, 3) the starts, i (n, 3), target and u (n,): the iterates, their residuals (n, 3), which
        states met a singular Jacobian, and the iterates' assembly branch (n, 3: det J, J_11, J_22).  A state
        stops once its step is below STEP_SMALL and its constraints are met, or when its step is not finite
        (a dead point: it would not move again)."""
        iterations = self.max_iterations if max_iterations is None else max_iterations
        r = self.newton_k(*self._args(q, i, target, u), self.tolerance, STEP_SMALL, iterations)
        return r[:, :3], r[:, 3:6], r[:, 9] != 0, r[:, 6:9]


def _met(r, tolerance):
    """Every constraint within the tolerance (a NaN residual is not)."""
    return _max_abs(r) <= tolerance


def _put3(dst, src):
    """dst[...] = src for points (..., 3), a column at a time (see _max_abs)."""
    src = np.asarray(src)
    for j in range(3):
        dst[..., j] = src[..., j]


def _max_abs(a, b=None):
    """The largest |a - b| (|a| without b) over the last axis, of length 3, as np.max would (NaN if any is
    NaN).  A column at a time: NumPy's loops over so short a last axis (and its reductions over it) cost
    several times these passes over the columns, the same arithmetic."""
    m = np.asarray(np.abs(a[..., 0] if b is None else a[..., 0] - b[..., 0]))
    for j in (1, 2):
        np.maximum(m, np.abs(a[..., j] if b is None else a[..., j] - b[..., j]), out=m)
    return m


def _nearest_turn(q, design, with_turn=False):
    """The turn of each angle nearest the design pose (q itself, to the bit, where it is within π), and with
    ``with_turn`` the largest of each state's three turns from the design pose."""
    turn = _max_abs(q, design)
    far = np.flatnonzero(turn > np.pi)
    if far.size:
        q = q.copy()
        q[far] = design[far] + np.remainder(q[far] - design[far] + np.pi, 2 * np.pi) - np.pi
        turn[far] = _max_abs(q[far], design[far])
    return (q, turn) if with_turn else q


def _jacobian(d, q, i, target, u):
    return fw.closure_jacobian(q[..., 0], q[..., 1], q[..., 2], *_geometry_args(d), i, d.l_I, target, u)


def _continue(corner, solver, design, sign0, travel, steering, u, base, q1, met1, sign1, q_guess):
    """Continuation along the straight line from the design pose (fraction 0) to each state's inputs
    (fraction 1), each state choosing its own steps: each step predicted along the path's tangent (at
    first the first-order start's q_guess, then the secant of the last step) and kept if Newton converges
    on the design pose's branch close to the prediction, and halved otherwise; a state whose step falls below CONTINUATION_MIN
    has met a dead point.  q1, met1, sign1: the first attempt's result, for the reason of such a state.
    Returns the solution, the fraction reached, the residuals, singular and the status."""
    m = design.shape[0]
    q, v = design.copy(), q_guess - design  # v: dq per unit of the way
    s, h = np.zeros(m), np.full(m, CONTINUATION_MAX)
    r = np.zeros((m, 3))
    active, blocked = np.ones(m, dtype=bool), np.zeros(m, dtype=bool)
    with np.errstate(all="ignore"):
        while np.any(active):
            a = np.flatnonzero(active)
            s_new = np.minimum(s[a] + h[a], 1.0)
            hh = s_new - s[a]
            pred = q[a] + v[a] * hh[:, None]
            i_s, _ = inner_joint(corner, s_new * steering[a], u[a], rate=False)
            tgt = base + s_new * travel[a]
            qn, rn, _, branch = solver.newton(pred, i_s, tgt, u[a], CONTINUATION_ITERATIONS)
            acc = (_met(rn, solver.tolerance) & (np.sign(branch[:, 0]) == sign0[a])
                   & (_max_abs(qn, q[a]) <= CONTINUATION_JUMP)
                   & (_max_abs(qn, pred) <= CONTINUATION_CORRECTION))
            k = a[acc]
            v[k] = (qn[acc] - q[k]) / hh[acc][:, None]
            q[k], r[k], s[k] = qn[acc], rn[acc], s_new[acc]
            h[k] = np.minimum(2 * h[k], CONTINUATION_MAX)
            active[k[s[k] >= 1.0]] = False
            k = a[~acc]
            h[k] /= 2
            stop = k[h[k] < CONTINUATION_MIN]
            active[stop], blocked[stop] = False, True
    status = np.where(_max_abs(q, design) > np.pi / 2, 3, 0).astype(np.int8)
    singular = np.zeros(m, dtype=bool)
    b = np.flatnonzero(blocked)
    if b.size:  # where the closure can still be met: Newton from the end of the branch, or the first attempt
        i_b, _ = inner_joint(corner, steering[b], u[b], rate=False)
        tgt = base + travel[b]
        qb, rb, singular[b], branch = solver.newton(q[b], i_b, tgt, u[b])
        metb = _met(rb, solver.tolerance)
        sb = np.sign(branch[:, 0])
        use1 = ~metb & met1[b]
        qb[use1], rb[use1], sb[use1], metb[use1] = q1[b][use1], 0.0, sign1[b][use1], True
        q[b], r[b] = _nearest_turn(qb, design[b]), rb
        status[b] = np.where(metb, np.where(sb == sign0[b], 4, 2), 1)
    return q, s, r, singular, status


def _first_order(corner, side, travel_of):
    """Side ``side``'s design pose q0 and its rates dq/d travel, dq/d steering (3,) each."""
    return _first_orders(corner, side)[travel_of]


def _first_orders(corner, side):
    """_first_order for both travel inputs: {travel_of: (q0, dq/d travel, dq/d steering)}, from one evaluation of
    the design pose's outputs and rates (the ball joint's travel rescales the wheel's)."""
    d = corner.paper
    base = np.array([d.theta_oa, d.theta_bc, side * d.alpha_K])
    i, i_rate = inner_joint(corner, 0.0, np.array(side))
    out = _outputs(corner, base, i, np.array(d.points["k"][2]), np.array(side))
    r = _rates(d, base, i, i_rate, np.array(side), out)
    dq_t, dq_s = r["dq_dtravel"], r["dq_dsteering"]
    # per unit Δz_a: the ball joint turns about the arm's axis, dA/dθ_oa = -x_L × A
    return {"wheel": (base, dq_t, dq_s), "ball": (base, dq_t / (-np.cross(_arm_axis(d), out["A"]))[2] / dq_t[0], dq_s)}


def _first_guess(corner, travel, steering, u, travel_of, first=None):
    """The design pose moved to first order, q0 + (dq/d travel) travel + (dq/d steering) steering,
    with the rates of each side's design pose (``first``: _first_order's, by side, if at hand): about two
    Newton steps fewer than from the design."""
    q = np.empty(travel.shape + (3,))
    for side in (1.0, -1.0):
        sel = u == side
        if not np.any(sel):
            continue
        base, dq_t, dq_s = _first_order(corner, side, travel_of) if first is None else first[side]
        if sel.all():  # (a column at a time: NumPy's loops over a last axis of 3 are slow)
            for j in range(3):
                np.add(base[j] + dq_t[j] * travel, dq_s[j] * steering, out=q[:, j])
        else:
            q[sel] = base + dq_t * travel[sel][..., None] + dq_s * steering[sel][..., None]
    return q


def _arm_axis(d):
    """x_L of (2): the lower arm's axis, (cos φ_L cos θ_L, cos φ_L sin θ_L, sin φ_L)."""
    return np.array([np.cos(d.phi_L) * np.cos(d.theta_L), np.cos(d.phi_L) * np.sin(d.theta_L), np.sin(d.phi_L)])


# The columns of the kernel closure_outputs (derive/model/closure.py OUTPUT_POINTS, OUTPUT_SCALARS; a test
# holds the two lists together): each point's x, y, z, then the angles and lengths
_KERNEL_POINTS = ("A", "B", "G", "H", "J", "K", "E", "P", "spindle")
_KERNEL_SCALARS = ("alpha", "sigma", "lam", "gamma", "theta_K", "eps", "scrub_radius", "trail", "kingpin_offset",
                   "spring_length", "kingpin_length", "tie_rod_length")
# the other outputs of a state, computed in NumPy: per state, then the rates
_PER_STATE = ("wheel_travel", "ball_joint_dz", "alpha_K_from_design", "toe_in", "theta_L", "phi_L", "theta_U", "phi_U",
              "phi_kh")
_RATE_SCALARS = ("camber_gain", "bump_steer", "toe_in_gain", "steer_rate", "camber_per_steer", "spring_rate",
                 "motion_ratio")
_RATE_VECTORS = ("dq_dtravel", "dq_dsteering")


def _outputs(corner, q, i, target, u, layout=None, out=None):
    """Every output of states q but the rates and the steering, written into ``out`` (layout.width, ...),
    a new array if None; returns them by name, views of ``out``.  The points, angles and lengths are one
    pass of the kernel closure_outputs, in place."""
    d, free_length = corner.paper, corner.spring.free_length
    layout = Layout(False, False) if layout is None else layout
    out = np.empty((layout.width,) + np.shape(q)[:-1]) if out is None else out
    v = layout.views(out)
    _put3(v["q"], q)
    th_oa, th_bc, a_K = (v["q"][..., j] for j in range(3))
    fw.closure_outputs(th_oa, th_bc, a_K, d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_J,
                       d.l_K, d.eps, d.spindle_offset, u, d.l_G, d.l_GH, d.phi_kh, i, d.p_L, d.points["q"],
                       corner.hardpoints.wheel_radius, out=np.moveaxis(out[layout.kernel], 0, -1))
    np.subtract(v["K"][..., 2], d.points["k"][2], out=v["wheel_travel"])
    np.subtract(v["A"][..., 2], d.points["a"][2], out=v["ball_joint_dz"])
    np.subtract(a_K, np.multiply(u, d.alpha_K), out=v["alpha_K_from_design"])
    np.multiply(np.negative(u), v["alpha"], out=v["toe_in"])
    for name in ("theta_L", "phi_L", "theta_U", "phi_U", "phi_kh"):  # the design's, per state
        v[name][...] = getattr(d, name)
    _put3(v["I"], i)
    v["side"][...], v["target"][...] = u, target
    if free_length is not None and "spring_deflection" in v:
        fw.spring_deflection(free_length, v["spring_length"], out=v["spring_deflection"])
    return v


def _rates(d, q, i, i_rate, u, out, travel_of="wheel"):
    """Derivatives with respect to the wheel travel and the steering input: dq = J^-1 (-∂r/∂input)
    with the generated Jacobian of the wheel-travel residuals (implicit function theorem).  The
    steering rates hold the travel input of the solve fixed: the wheel centre's height, or with
    travel_of="ball" the ball joint's (Δz_a)."""
    jac = _jacobian(d, q, i, out["target"], u)
    hi = out["H"] - i
    dr3 = -np.sum(hi / np.linalg.norm(hi, axis=-1, keepdims=True) * i_rate, axis=-1)  # ∂r3/∂(steering)
    rhs = np.zeros(q.shape + (2,))
    rhs[..., 0, 0] = 1.0  # ∂r1/∂z_k = -1
    rhs[..., 2, 1] = -dr3
    bad = ~np.all(np.isfinite(jac), axis=(-2, -1))
    jac = np.where(bad[..., None, None], np.eye(3), jac)
    dq = np.linalg.solve(jac, rhs)
    dq[bad] = np.nan
    if travel_of == "ball":  # hold the ball joint's height, i.e. θ_oa (z_A depends on θ_oa alone)
        dq[..., :, 1] -= dq[..., :, 0] * (dq[..., 0, 1] / dq[..., 0, 0])[..., None]
    ds = np.einsum("...ij,...jk->...ik", fw.closure_spindle_rates(q[..., 0], q[..., 1], q[..., 2], *_wheel_args(d), u), dq)
    s = out["spindle"]
    dsigma = -ds[..., 2, :] / np.cos(out["sigma"])[..., None]
    dalpha = u[..., None] * (-s[..., 1, None] * ds[..., 0, :] + s[..., 0, None] * ds[..., 1, :]) / \
        (s[..., 0] ** 2 + s[..., 1] ** 2)[..., None]
    # the spring seat turns with the lower arm about its axis x_L: dP/dθ_oa = -x_L × P (frame (2))
    dp = -np.cross(_arm_axis(d), out["P"])
    pq = out["P"] - d.points["q"]
    dl = np.sum(pq * dp, axis=-1) / np.linalg.norm(pq, axis=-1)
    return dict(camber_gain=dsigma[..., 0], bump_steer=dalpha[..., 0], toe_in_gain=-u * dalpha[..., 0],
                steer_rate=dalpha[..., 1], camber_per_steer=dsigma[..., 1],
                spring_rate=dl * dq[..., 0, 0], motion_ratio=-dl * dq[..., 0, 0], dq_dtravel=dq[..., 0],
                dq_dsteering=dq[..., 1])

