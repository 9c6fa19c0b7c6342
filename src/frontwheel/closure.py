"""Linkage closure: from a corner and its motion inputs to every quantity of the paper.

:func:`solve` takes a :class:`frontwheel.model.Corner` (or a :class:`frontwheel.geometry.DoubleWishbone`,
made one for the call), the wheel travel (or the lower ball joint's Δz_a, as the paper does) and the steering
input (rack travel, or the Pitman arm's angle α_P), each an array, broadcast
together, and solves the three constraints of the corner (kingpin length,
tie-rod length, the travel) for all states at once by Newton's method, the
generated kernel ``closure_newton_*`` (which iterates the generated step
``closure_step_*`` and checks each state with ``closure_check_*``, state by
state, in C).  The unknowns are the paper's own angles θ_oa, θ_bc and α_K.
The solver itself, for one block of states, is :mod:`frontwheel._linkage`; this module checks the arguments,
splits the states into blocks over threads (or a dask graph) and names the outputs.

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

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from frontwheel import _linkage
from frontwheel._dask import closure_graph, is_dask
from frontwheel._fields import Fields, scalars
from frontwheel._linkage import MAX_ITERATIONS, MAX_SOLVER_ITERATIONS, PITMAN_TURN, STEP_SMALL, TOLERANCE  # noqa: F401
from frontwheel.hardpoints import DoubleWishbone
from frontwheel.model import Corner

__all__ = ["solve", "Closure", "OUTPUTS", "TOLERANCE", "MAX_ITERATIONS"]

PARALLEL_MIN = 20_000  # states: a thread of solve() gets at least this many (below, one thread is faster)
# states: solve() works on blocks of at most this many at once: its work arrays (about 1.5 kB per state) are
# reused from block to block, where a block of 10^6 spends as long again in page faults and memory traffic.  On
# the bench's 10^6-state grid (best of 5, interleaved, three runs): 16 384 and 32 768 within 3% of each other on one
# thread, 32 768 1.91-1.94x on two against 1.67-1.78x (half the blocks: less of the threads' time is the Python
# between kernels, which holds the GIL); 131 072 a quarter slower on one thread (out of the caches)
BLOCK = 32_768


# Every output of solve(): what it is, its unit and its sign convention.  Points are (..., 3) in the
# paper's xyz frame of the side (origin O; add corner.paper.origin for the suspension's frame).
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
    unit and convention.  ``corner``: the :class:`frontwheel.model.Corner` the states were solved for
    (:mod:`frontwheel.loads` refuses them with another, by its fingerprint); ``geometry``: its hardpoints."""

    OUTPUTS = OUTPUTS
    WHAT = "closure output"


def inner_joint(corner, steering, u, rate=True):
    """The inner tie-rod joint I of each state (paper xyz of the side) of a corner (a Corner or a DoubleWishbone)
    and its rate with respect to the steering input (None with ``rate=False``)."""
    return _linkage.inner_joint(Corner.of(corner), steering, u, rate)


def default_jobs() -> int:
    """The threads a large solve uses by default: the cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # (not on every platform)
        return max(1, os.cpu_count() or 1)


def solve(corner: Corner | DoubleWishbone, travel=0.0, steering=0.0, side=1.0, *, travel_of="wheel", rates=True,
          tolerance=TOLERANCE, max_iterations=MAX_ITERATIONS, jobs=None) -> Closure:
    """Solve the corner for every state of the broadcast inputs.

    corner: a :class:`frontwheel.model.Corner`, or its hardpoints, a DoubleWishbone (made a Corner for the call).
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
    corner = Corner.of(corner)
    if any(is_dask(x) for x in (travel, steering, side)):
        options = dict(jobs=1 if jobs is None else jobs, travel_of=travel_of, rates=rates, tolerance=tolerance,
                       max_iterations=max_iterations)
        return Closure(closure_graph(solve, corner, travel, steering, side, options), corner)
    travel, steering, u = np.broadcast_arrays(np.asarray(travel, dtype=np.float64),
                                              np.asarray(steering, dtype=np.float64), side_arr)
    setup = _linkage.Setup(corner, travel_of, tolerance, max_iterations)
    shape, n = travel.shape, travel.size
    layout = _linkage.Layout(corner.spring.free_length is not None, rates)
    threads = max(1, min(default_jobs() if jobs is None else int(jobs), n // PARALLEL_MIN))
    count = max(1, -(-n // BLOCK))
    # contiguous blocks of the flattened states, solved on the threads, each written in its place in the whole
    # (a join after the threads would copy on one core)
    start = np.linspace(0, n, count + 1).astype(np.intp)
    whole = (np.empty((layout.width, n)), np.empty(n, dtype=bool), np.empty(n, dtype=object))

    def one(k):
        part = slice(start[k], start[k + 1])
        _linkage.solve_block(setup, *(_flat_part(a, part.start, part.stop) for a in (travel, steering, u)), layout,
                             whole[0][:, part], whole[1][part], whole[2][part], rates)

    if threads <= 1:
        for k in range(count):
            one(k)
    else:
        with ThreadPoolExecutor(threads) as pool:
            list(pool.map(one, range(count)))
    v = layout.fields(*whole, shape)
    return Closure(scalars({name: v[name] for name in OUTPUTS if name in v}), corner)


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
