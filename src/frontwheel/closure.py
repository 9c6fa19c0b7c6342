"""Linkage closure: from a geometry and its motion inputs to every quantity of the paper.

:func:`solve` takes a :class:`frontwheel.geometry.DoubleWishbone`, the wheel
travel (or the lower ball joint's Δz_a, as the paper does) and the steering
input (rack travel, or the Pitman arm's angle α_P), each an array, broadcast
together, and solves the three constraints of the corner (kingpin length,
tie-rod length, the travel) for all states at once by Newton's method, the
generated kernel ``closure_newton_*`` (which iterates the generated step
``closure_step_*`` and checks each state with ``closure_check_*``, state by
state, in C).  The unknowns are the paper's own angles θ_oa, θ_bc and α_K.

Conventions: paper xyz of the side (origin O, x forward, y outward, z up),
metres and radians; ``side`` is u, +1 left and -1 right.  Wheel travel is
the wheel centre's vertical displacement from the design pose, + = bump.
Rack travel moves the inner tie-rod joints along the body's y axis, + =
towards the vehicle's left.  α_P turns the Pitman arm about its axis
(right-hand rule, as the steering JSON's "Direction" points).

A state that cannot be assembled is reported (``ok`` False, ``reason`` and
``constraint``: the value of the offending constraint in metres); the other
states are kept.  There is no least-squares fallback.

Each state is solved on its own, and its result (every output, ``ok``,
``reason``, ``constraint``) is the same, bit for bit, whatever else is in the
call: Newton's method stops state by state, and every choice is the state's
own.  The first attempt starts from the design pose moved to first order in
the state's inputs and is kept if it converges near that start on the design
pose's assembly branch (the closure Jacobian's determinant, and the arms' and
the upright's own terms of it, of the design pose's sign) without turning
over centre.  Any other state is solved by continuation: from the design pose
along the straight line to its inputs, in steps it chooses for itself (halved
where Newton does not converge, jumps or changes the determinant's sign).  An
``ok`` state is therefore on the design pose's branch, reached from it
without passing a dead point.  A state the branch does not reach is reported:
"other assembly branch" (the closure is met there only with the
determinant's sign reversed), "beyond a dead point" (met, but not on a path
from the design pose without one), or the constraint that cannot be met; a
state reached with an arm or the upright turned more than 90° is "over
centre".  No state is given as a wrong solution.

The domain: any finite travel and steering, each state on its own.  One that no linkage of these links can
reach (a travel target farther from O than the wheel centre, or the ball joint, can be: the lower arm's
length and the upright's reach; a rack travel that takes the inner tie-rod joint out of the tie rod's reach
at any travel; a Pitman arm turned more than a full turn, PITMAN_TURN) is "beyond the corner's reach", not
solved, with ``constraint`` how far beyond (m).  An input that is not finite is a state's own reason too.
An argument wrong for the whole call (a side other than ±1, a tolerance outside 0 to 1 m, max_iterations not
a whole number from 1 to 10^4) is a ValueError naming it.  No floating-point warning escapes.
"""
from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import frontwheel as fw
from frontwheel._dask import closure_graph, is_dask
from frontwheel._fields import Fields, scalars
from frontwheel.hardpoints import DoubleWishbone, PitmanSteering
from frontwheel.paper import describe

__all__ = ["solve", "Closure", "OUTPUTS", "TOLERANCE", "MAX_ITERATIONS"]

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
PARALLEL_MIN = 20_000  # states: a thread of solve() gets at least this many (below, one thread is faster)
# states: solve() works on blocks of at most this many at once: its work arrays (about 1.5 kB per state) are
# reused from block to block, where a block of 10^6 spends as long again in page faults and memory traffic.  On
# the bench's 10^6-state grid (best of 5, interleaved, three runs): 16 384 and 32 768 within 3% of each other on one
# thread, 32 768 1.91-1.94x on two against 1.67-1.78x (half the blocks: less of the threads' time is the Python
# between kernels, which holds the GIL); 131 072 a quarter slower on one thread (out of the caches)
BLOCK = 32_768
PITMAN_TURN = 2 * math.pi  # rad: a Pitman arm's angle beyond a full turn is outside the domain
MAX_SOLVER_ITERATIONS = 10_000  # the most the solver kernel takes
_CONSTRAINTS = ("travel target", "kingpin length |AB| - l_B", "tie-rod length |HI| - l_I")
_REASONS = ("the travel cannot be reached (an arm would pass over centre)",
            "the arms cannot hold the kingpin's length (the ball joints are out of reach)",
            "the tie rod cannot reach the knuckle arm (too short or too long for this travel and steering)")


# Every output of solve(): what it is, its unit and its sign convention.  Points are (..., 3) in the
# paper's xyz frame of the side (origin O; add describe(g).origin for the suspension's frame).
OUTPUTS = {
    "ok": "bool: the state assembled (every constraint within the tolerance, on the design pose's assembly branch "
          "reached from it without a dead point, nothing over centre)",
    "reason": "str: why a state did not assemble, with the offending constraint's value; '' if ok",
    "constraint": "m: the largest constraint residual of a state that did not converge (0 otherwise)",
    "wheel_travel": "m: the wheel centre's vertical travel from the design pose, + = bump",
    "ball_joint_dz": "m: the lower ball joint's vertical displacement Δz_a from the design pose (the paper's stroke)",
    "steering": "m or rad: the steering input as given (rack travel, + = to the vehicle's left; or α_P, right-hand "
                "about the Pitman arm's axis: + steers right, as a negative Chrono steering input does)",
    "side": "u: +1 left, -1 right",
    "target": "m: the height (z) the travel input asks of the wheel centre or the ball joint",
    "theta_oa": "rad: lower arm's angle θ_oa of (2), (16)",
    "theta_bc": "rad: upper arm's angle θ_bc of (3), (17)",
    "alpha_K": "rad: kingpin rotation angle α_K of (10), left positive on both wheels",
    "alpha_K_from_design": "rad: α_K minus its design value",
    "alpha": "rad: steer angle α of (4), left positive on both wheels",
    "sigma": "rad: camber σ of (4) against the body, top outward positive",
    "lam": "rad: kingpin inclination λ (front view), top inward positive",
    "gamma": "rad: caster γ (side view), top rearward positive",
    "theta_K": "rad: θ_K of (5), (6)",
    "eps": "rad: ε, the spindle's angle to the kingpin's downward direction (10)",
    "theta_L": "rad: θ_L of the lower arm's axis (2) (fixed in the body)",
    "phi_L": "rad: φ_L of the lower arm's axis (2)",
    "theta_U": "rad: θ_U of the upper arm's axis (3)",
    "phi_U": "rad: φ_U of the upper arm's axis (3)",
    "phi_kh": "rad: φ_kh, the knuckle arm GH from the spindle JK about the kingpin (fixed in the upright)",
    "A": "m: lower ball joint", "B": "m: upper ball joint", "G": "m: foot of H on the kingpin",
    "H": "m: outer tie-rod joint", "I": "m: inner tie-rod joint", "J": "m: the kingpin's point nearest the spindle",
    "K": "m: wheel centre", "E": "m: contact centre, one tyre radius below K in the wheel plane",
    "P": "m: spring seat on the lower arm", "spindle": "1: unit spin axis, outward",
    "toe_in": "rad: toe-in of this wheel, front of the wheel inward positive (= -u α)",
    "camber": "rad: camber = σ, top outward positive",
    "caster": "rad: caster = γ", "kpi": "rad: kingpin inclination = λ",
    "scrub_radius": "m: contact centre outboard of the kingpin axis where the axis meets the ground "
                    "(the horizontal plane through E), along the wheel's lateral axis on the ground: + = positive scrub",
    "trail": "m: mechanical trail, the kingpin axis at the ground ahead of the contact centre along the wheel's "
             "heading: + = positive trail",
    "kingpin_offset": "m: wheel centre outboard of the kingpin axis at the wheel centre's height, along the wheel's "
                      "lateral axis",
    "spring_length": "m: spring length l_S = |PQ| (20)",
    "spring_deflection": "m: δ = l_S(0) - l_S (21), compression positive (where the geometry has a free length)",
    "kingpin_length": "m: |AB| (held at its design value l_B)",
    "tie_rod_length": "m: |HI| (held at its design value l_I)",
    "camber_gain": "rad/m: dσ/d(wheel travel)",
    "bump_steer": "rad/m: dα/d(wheel travel), left positive",
    "toe_in_gain": "rad/m: d(toe-in)/d(wheel travel)",
    "steer_rate": "rad per steering unit: dα/d(steering input), the travel input of the solve held",
    "camber_per_steer": "rad per steering unit: dσ/d(steering input), the travel input of the solve held",
    "spring_rate": "1: dl_S/d(wheel travel) (negative: the spring shortens in bump)",
    "motion_ratio": "1: spring compression per wheel travel, -dl_S/d(wheel travel)",
    "dq_dtravel": "(..., 3): d(θ_oa, θ_bc, α_K)/d(wheel travel) [rad/m]",
    "dq_dsteering": "(..., 3): d(θ_oa, θ_bc, α_K)/d(steering input)",
}


class Closure(Fields):
    """Solved states: every field is an array over the broadcast shape of the inputs ((..., 3)
    for points).  ``ok`` marks the states that assembled; elsewhere the values are NaN and
    ``reason`` says why.  ``OUTPUTS[name]`` (or ``Closure.describe(name)``) gives each field's
    unit and convention.  ``geometry``: the geometry the states were solved for (:mod:`frontwheel.loads`
    refuses them with another, :func:`frontwheel.geometry.fingerprint`)."""

    OUTPUTS = OUTPUTS
    WHAT = "closure output"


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


def inner_joint(g: DoubleWishbone, steering, u, d=None, rate=True):
    """The inner tie-rod joint I of each state (paper xyz of the side) and its rate with respect to the
    steering input (None with ``rate=False``; ``d``: ``describe(g)``, if already at hand)."""
    i0 = (describe(g) if d is None else d).points["i"]
    steering = np.asarray(steering, dtype=np.float64)
    u = np.asarray(u, dtype=np.float64)
    if isinstance(g.steering, PitmanSteering):
        move = g.steering.link_translation(steering)
        return i0 + _own(move, u), (_own(g.steering.link_rate(steering), u) if rate else None)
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


def default_jobs() -> int:
    """The threads a large solve uses by default: the cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # (not on every platform)
        return max(1, os.cpu_count() or 1)


def solve(g: DoubleWishbone, travel=0.0, steering=0.0, side=1.0, *, travel_of="wheel", rates=True,
          tolerance=TOLERANCE, max_iterations=MAX_ITERATIONS, jobs=None) -> Closure:
    """Solve the corner for every state of the broadcast inputs.

    travel: wheel travel [m] (``travel_of="wheel"``, the wheel centre's vertical displacement,
        + = bump) or the lower ball joint's Δz_a [m] (``travel_of="ball"``).
    steering: rack travel [m] (+ = towards the vehicle's left), or for a Pitman-arm geometry the
        arm's angle α_P [rad].
    side: u, +1 left, -1 right.
    rates: also the derivatives with respect to the wheel travel and the steering input, from the
        generated Jacobian (camber gain, bump steer, motion ratio).
    tolerance: every constraint within this [m] (TOLERANCE, 1e-12 m; more than 0, less than 1); max_iterations:
        Newton steps per state from the first-order start (MAX_ITERATIONS; 1 to 10^4, what the solver kernel
        takes).
    jobs: threads to solve on (default :func:`default_jobs`, the machine's cores), each with at least
        PARALLEL_MIN states (a small call runs on the calling thread); the states are split into contiguous
        blocks of at most BLOCK, which the threads take in turn; the kernels release the GIL.  Each
        state is solved on its own, so the result is the same, bit for bit, whatever ``jobs`` is and
        however the states are blocked.

    Any input a dask array: nothing is solved yet.  Each block (chunk) of the broadcast inputs becomes one
    task, solved by this function on ``jobs`` threads (default 1: the dask scheduler runs the blocks in
    parallel, on its threads or a cluster's workers), and every field of the Closure is a dask array of
    those tasks' results, chunked as the inputs.  ``Closure.compute()`` computes every field at once; a
    reduction of a few fields (``c.camber.max().compute()``) needs the blocks' results only one at a time.
    The values are the NumPy solve's, bit for bit.  A side other than ±1 in a dask ``side`` is found when
    its block is solved (ValueError then); the inputs' chunk sizes must be known.

    The float fields of a NumPy solve are views of one (field, state) array (a point's (..., 3) is not
    C-contiguous); a field kept on its own keeps that whole array alive: copy it (``np.array(c.camber)``)
    to keep only it.
    """
    if travel_of not in ("wheel", "ball"):
        raise ValueError(f"travel_of must be 'wheel' or 'ball', not {travel_of!r}")
    if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float, np.integer, np.floating)) or \
            not 0 < tolerance < 1:
        raise ValueError(f"tolerance must be a length in metres between 0 and 1, not {tolerance!r}")
    if (isinstance(max_iterations, bool) or not isinstance(max_iterations, (int, np.integer))
            or not 1 <= max_iterations <= MAX_SOLVER_ITERATIONS):
        raise ValueError(f"max_iterations must be a whole number from 1 to {MAX_SOLVER_ITERATIONS}, not {max_iterations!r}")
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, (int, np.integer)) or jobs < 1):
        raise ValueError(f"jobs must be a whole number of threads, at least 1, not {jobs!r}")
    if not is_dask(side):
        side_arr = np.asarray(side, dtype=np.float64)
        if not np.all((side_arr == 1.0) | (side_arr == -1.0)):
            raise ValueError("side must be +1 (left) or -1 (right)")
    if any(is_dask(x) for x in (travel, steering, side)):
        options = dict(jobs=1 if jobs is None else jobs, travel_of=travel_of, rates=rates, tolerance=tolerance,
                       max_iterations=max_iterations)
        return Closure(closure_graph(solve, g, travel, steering, side, options), g)
    travel, steering, u = np.broadcast_arrays(np.asarray(travel, dtype=np.float64),
                                              np.asarray(steering, dtype=np.float64), side_arr)
    setup = _Setup(g, travel_of, tolerance, max_iterations)
    shape, n = travel.shape, travel.size
    layout = _Layout(g.spring_free_length is not None, rates)
    threads = max(1, min(default_jobs() if jobs is None else int(jobs), n // PARALLEL_MIN))
    count = max(1, -(-n // BLOCK))
    # contiguous blocks of the flattened states, solved on the threads, each written in its place in the whole
    # (a join after the threads would copy on one core)
    start = np.linspace(0, n, count + 1).astype(np.intp)
    whole = (np.empty((layout.width, n)), np.empty(n, dtype=bool), np.empty(n, dtype=object))

    def one(k):
        part = slice(start[k], start[k + 1])
        _solve(setup, *(_flat_part(a, part.start, part.stop) for a in (travel, steering, u)), layout,
               whole[0][:, part], whole[1][part], whole[2][part], rates)

    if threads <= 1:
        for k in range(count):
            one(k)
    else:
        with ThreadPoolExecutor(threads) as pool:
            list(pool.map(one, range(count)))
    return layout.closure(*whole, shape, g)


def _flat_part(a, start, stop):
    """a.reshape(-1)[start:stop], 0 <= start < stop <= a.size, copying no more of a than that part (on the
    thread that solves it: a broadcast input, as a grid's axes are, is not flattened whole on one core first).
    It may be a view of the caller's array, perhaps read-only: the solve only reads its inputs."""
    if stop <= start or a.flags.c_contiguous or a.ndim <= 1:
        return np.ascontiguousarray(a.reshape(-1)[start:stop])
    row = a[0].size  # elements per index of the first axis
    first, last = start // row, (stop - 1) // row
    if first == last:
        return _flat_part(a[first], start - first * row, stop - first * row)
    middle = [np.ascontiguousarray(a[first + 1:last]).reshape(-1)] if last > first + 1 else []
    return np.concatenate([_flat_part(a[first], start - first * row, row), *middle,
                           _flat_part(a[last], 0, stop - last * row)])


class _Layout:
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

    def closure(self, out, ok, reason, shape, g):
        """The Closure of a solve's outputs: out (width, n), ok and reason (n,), for inputs of ``shape``, of the
        geometry g."""
        out, ok, reason = out.reshape((self.width,) + shape), ok.reshape(shape), reason.reshape(shape)
        v = self.views(out)
        q = v.pop("q")
        v.update(theta_oa=q[..., 0], theta_bc=q[..., 1], alpha_K=q[..., 2], camber=v["sigma"], caster=v["gamma"],
                 kpi=v["lam"], ok=ok, reason=reason)
        return Closure(scalars({name: v[name] for name in OUTPUTS if name in v}), g)


class _Setup:
    """What every block of a solve shares, computed once: the geometry's description, the Newton solver, and
    per side (u = +1, -1) the design pose, its assembly branch (the sign of the Jacobian's determinant, and
    of the arms' and the upright's own terms ∂|AB|/∂θ_bc, ∂|HI|/∂α_K: the Jacobian is lower triangular but
    for its first row) and its first-order rates."""

    def __init__(self, g, travel_of, tolerance, max_iterations):
        d = describe(g)
        self.g, self.d, self.travel_of, self.tolerance = g, d, travel_of, tolerance
        self.base = d.points["k"][2] if travel_of == "wheel" else d.points["a"][2]
        self.solver = _Solver(travel_of, _geometry_args(d), d.l_I, tolerance, max_iterations)
        # the corner's reach: |A| = l_L from O whatever the linkage does, K and H at fixed distances from A, I at
        # l_I from H; a state beyond it cannot assemble and is not solved
        a = d.points["a"]
        self.reach = d.l_L + (float(np.linalg.norm(d.points["k"] - a)) if travel_of == "wheel" else 0.0)
        self.reach_of = "wheel centre" if travel_of == "wheel" else "lower ball joint"
        self.reach_i = d.l_L + float(np.linalg.norm(d.points["h"] - a)) + d.l_I
        self.pitman = isinstance(g.steering, PitmanSteering)
        self.first, self.branch = {}, {}
        for side in (1.0, -1.0):
            design = np.array([d.theta_oa, d.theta_bc, side * d.alpha_K])
            branch = self.solver.check(design, inner_joint(g, 0.0, np.array(side), d, rate=False)[0], np.array(self.base),
                                       np.array(side))[3:]
            self.branch[side] = (design, np.sign(branch[0]), np.sign(branch[1:]))
            self.first[side] = _first_order(g, d, side, travel_of)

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


def _solve(setup, travel, steering, u, layout, out, ok, reason, rates):
    """solve() on one thread, for one block of states: travel, steering and u (n,), broadcast and checked.
    Writes the outputs into out (layout.width, n), ok and reason (n,)."""
    g, d, solver, travel_of, tolerance = setup.g, setup.d, setup.solver, setup.travel_of, setup.tolerance
    travel_in, steering_in = travel, steering
    bad_input = ~(np.isfinite(travel) & np.isfinite(steering))
    far_travel, far_steering, excess = setup.beyond(travel, steering, u)
    skip = bad_input | far_travel | far_steering
    if np.any(skip):  # solved at the design pose, reported as not assembled
        travel, steering = np.where(skip, 0.0, travel), np.where(skip, 0.0, steering)
    i, i_rate = inner_joint(g, steering, u, d, rate=rates)
    base = setup.base
    target = base + travel
    n = travel.size
    design, sign0, terms0 = setup.per_side(u)
    # 1. Newton from the design pose moved to first order in the inputs: kept if it converges on the design
    #    pose's assembly branch (the same sign of the Jacobian's determinant) without turning over centre
    q_guess = _first_guess(g, d, travel, steering, u, travel_of, setup.first)
    q, r, singular, branch = solver.newton(q_guess, i, target, u)
    met = _met(r, tolerance)
    q, turn = _nearest_turn(q, design, with_turn=True)
    # (far from the first-order start, or with the arms or the upright alone on another branch, a solution may
    # be on a part of the closure that does not connect with the design pose even with the determinant's sign
    # kept, as past two dead points: the continuation decides)
    good = (met & (np.sign(branch[:, 0]) == sign0) & (np.sign(branch[:, 1]) == terms0[:, 0])
            & (np.sign(branch[:, 2]) == terms0[:, 1]) & (_max_abs(q, q_guess) <= FIRST_ORDER_TRUST)
            & (turn <= np.pi / 2) & ~skip)
    # 2. Every other state: continuation from the design pose along the straight line to its inputs, in
    #    steps each state chooses for itself, staying on the design pose's branch
    retry = np.flatnonzero(~good & ~skip)
    status = np.zeros(n, dtype=np.int8)  # 0 ok, 1 not converged, 2 other branch, 3 over centre, 4 beyond a dead point
    reached = np.ones(n)  # how far along the path from the design pose the branch was followed
    if retry.size:
        qc, sc, rc, singc, stc = _continue(g, d, solver, design[retry], sign0[retry], travel[retry],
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
        v = _outputs(g, d, q, i, target, u, layout, out)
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


def _continue(g, d, solver, design, sign0, travel, steering, u, base, q1, met1, sign1, q_guess):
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
            i_s, _ = inner_joint(g, s_new * steering[a], u[a], d, rate=False)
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
        i_b, _ = inner_joint(g, steering[b], u[b], d, rate=False)
        tgt = base + travel[b]
        qb, rb, singular[b], branch = solver.newton(q[b], i_b, tgt, u[b])
        metb = _met(rb, solver.tolerance)
        sb = np.sign(branch[:, 0])
        use1 = ~metb & met1[b]
        qb[use1], rb[use1], sb[use1], metb[use1] = q1[b][use1], 0.0, sign1[b][use1], True
        q[b], r[b] = _nearest_turn(qb, design[b]), rb
        status[b] = np.where(metb, np.where(sb == sign0[b], 4, 2), 1)
    return q, s, r, singular, status


def _first_order(g, d, side, travel_of):
    """Side ``side``'s design pose q0 and its rates dq/d travel, dq/d steering (3,) each."""
    base = np.array([d.theta_oa, d.theta_bc, side * d.alpha_K])
    i, i_rate = inner_joint(g, 0.0, np.array(side), d)
    out = _outputs(g, d, base, i, np.array(d.points["k"][2]), np.array(side))
    r = _rates(d, base, i, i_rate, np.array(side), out)
    dq_t, dq_s = r["dq_dtravel"], r["dq_dsteering"]
    if travel_of == "ball":  # per unit Δz_a: the ball joint turns about the arm's axis, dA/dθ_oa = -x_L × A
        dq_t = dq_t / (-np.cross(_arm_axis(d), out["A"]))[2] / dq_t[0]
    return base, dq_t, dq_s


def _first_guess(g, d, travel, steering, u, travel_of, first=None):
    """The design pose moved to first order, q0 + (dq/d travel) travel + (dq/d steering) steering,
    with the rates of each side's design pose (``first``: _first_order's, by side, if at hand): about two
    Newton steps fewer than from the design."""
    q = np.empty(travel.shape + (3,))
    for side in (1.0, -1.0):
        sel = u == side
        if not np.any(sel):
            continue
        base, dq_t, dq_s = _first_order(g, d, side, travel_of) if first is None else first[side]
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


def _outputs(g, d, q, i, target, u, layout=None, out=None):
    """Every output of states q but the rates and the steering, written into ``out`` (layout.width, ...),
    a new array if None; returns them by name, views of ``out``.  The points, angles and lengths are one
    pass of the kernel closure_outputs, in place."""
    layout = _Layout(False, False) if layout is None else layout
    out = np.empty((layout.width,) + np.shape(q)[:-1]) if out is None else out
    v = layout.views(out)
    _put3(v["q"], q)
    th_oa, th_bc, a_K = (v["q"][..., j] for j in range(3))
    fw.closure_outputs(th_oa, th_bc, a_K, d.theta_L, d.phi_L, d.l_L, d.c, d.theta_U, d.phi_U, d.l_U, d.l_J,
                       d.l_K, d.eps, d.spindle_offset, u, d.l_G, d.l_GH, d.phi_kh, i, d.p_L, d.points["q"],
                       g.wheel_radius, out=np.moveaxis(out[layout.kernel], 0, -1))
    np.subtract(v["K"][..., 2], d.points["k"][2], out=v["wheel_travel"])
    np.subtract(v["A"][..., 2], d.points["a"][2], out=v["ball_joint_dz"])
    np.subtract(a_K, np.multiply(u, d.alpha_K), out=v["alpha_K_from_design"])
    np.multiply(np.negative(u), v["alpha"], out=v["toe_in"])
    for name in ("theta_L", "phi_L", "theta_U", "phi_U", "phi_kh"):  # the design's, per state
        v[name][...] = getattr(d, name)
    _put3(v["I"], i)
    v["side"][...], v["target"][...] = u, target
    if g.spring_free_length is not None and "spring_deflection" in v:
        fw.spring_deflection(g.spring_free_length, v["spring_length"], out=v["spring_deflection"])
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
