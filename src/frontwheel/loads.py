"""The load in every member of a corner: the balances (49)-(62) solved for the member forces.

:func:`solve` takes a corner (a :class:`frontwheel.model.Corner`, or its hardpoints, a DoubleWishbone, made one
for the call), states from :func:`frontwheel.closure.solve` and the spindle's force
and moments on the wheel ((34)-(39); :func:`spindle_loads` makes them from the road's forces on a
wheel at rest), and returns the force in each ball joint, the tie rod, the spring and the arms'
pivots, batched over any number of states by the generated kernel ``member_loads``.  :func:`corner`
finds, for a given tyre load, the wheel travel at which the spring law (66) carries it, with every
member force there.  A state carries the corner it was solved for, and a state of another corner
(one that moves otherwise: their fingerprints, :func:`frontwheel.geometry.fingerprint`, differ) is refused.

The unknowns and their conventions (``OUTPUTS`` has each with its unit):

* ``X_L, Y_L, Z_L``: the lower arm's force ON THE KINGPIN PART at the lower ball joint A, in the
  lower arm's axes (2) (x_L along its pivot axis, y_L along the arm O -> A, z_L normal to both);
* ``X_U, Y_U``: the upper arm's force on the kingpin part at B, in the upper arm's axes (3) (no z_U
  component: the upper arm turns freely about its axis and carries no spring, so its moment about the
  axis makes it zero);
* ``F_I``: the tie rod's force on the knuckle arm at H along H -> I: tension positive;
* ``X_L_p, Y_L_p, Z_L_p`` (X'_L, Y'_L, Z'_L), ``M_L_p``, ``M_Ly_p`` (M'_L about z_L, M'_Ly about y_L): the
  body's force and constraint moments on the lower arm at its pivot axis, lower-arm axes; the moments in
  the side's own coordinate sense (u times them is the physical moment: the right side's axes are a
  mirror image);
* ``X_U_p, Y_U_p, M_U``: the same for the upper arm (M_U about z_U through C);
* ``F_S``: the spring's force of (66), compression positive (it pushes the arm at P away from Q).

The body-axes forces (``lower_ball_joint``, ``upper_ball_joint``, ``tie_rod``, ``spring``,
``lower_pivot``, ``upper_pivot``, each (..., 3) in the side's xyz, the body named in ``OUTPUTS``) are
the same forces as vectors.

A state where the balances do not determine every member force (a tie rod whose line meets the
kingpin axis, a spring without a lever about the lower arm's axis) has ``rank`` < 15: the member
forces that the equations leave free are NaN (``determined`` False), the others are given if the
balances can hold at all, and ``reason`` says which.  The paper's equations never determine more than
the 15 unknowns: its own 14 and the lower arm's constraint moment about y_L (``M_Ly_p``), which it
leaves out because it vanishes with the spring seat on the line OA (22).

Bad input: an argument wrong for the whole call (a state of another geometry, a missing force, a tyre load,
rolling resistance or wheel weight below 0 (:func:`check_road_forces`, the rule the command line applies
too), a spring law without a rate) is a ValueError naming it.  A value of one state that is not finite (NaN
or infinite: a road force, the wheel's weight, a spindle force or moment) makes that state not ok, with a
reason of its own, ``rank`` 0 and nothing ``determined``; so does a member force beyond the range of a
double; the other states are as they would be alone.  No floating-point warning escapes.
"""
from __future__ import annotations

import numpy as np

import frontwheel as fw
from frontwheel import closure
from frontwheel._fields import Fields
from frontwheel.closure import Closure
from frontwheel.hardpoints import LIMITS, DoubleWishbone
from frontwheel.model import Corner
from frontwheel.paper import unit

__all__ = ["solve", "spindle_loads", "corner", "check_road_forces", "Loads", "OUTPUTS", "UNKNOWNS", "RANK_TOLERANCE"]

UNKNOWNS = ("X_L", "Y_L", "Z_L", "X_U", "Y_U", "F_I", "X_L_p", "Y_L_p", "Z_L_p", "M_L_p", "M_Ly_p",
            "X_U_p", "Y_U_p", "M_U", "F_S")
# A pivot of the system (a block's determinant over the product of its columns' lengths, between 0
# and 1) below this: the state is singular, and its rank is found from the system's singular values.
# (The kernel gives the pivots squared.)
RANK_TOLERANCE = 1e-9
G = 9.80665  # m/s^2, standard gravity

OUTPUTS = {
    "X_L": "N: lower arm's force on the kingpin part at the lower ball joint A, along x_L (the lower arm's pivot axis)",
    "Y_L": "N: the same along y_L (the arm, O -> A)",
    "Z_L": "N: the same along z_L (normal to the arm and its axis; up for an arm near horizontal)",
    "X_U": "N: upper arm's force on the kingpin part at the upper ball joint B, along x_U (its pivot axis)",
    "Y_U": "N: the same along y_U (the arm, C -> B); there is no z_U component",
    "F_I": "N: tie-rod force, tension positive (the tie rod pulls the knuckle arm at H towards I)",
    "X_L_p": "N: body's force on the lower arm at its pivot axis, along x_L (X'_L)",
    "Y_L_p": "N: the same along y_L (Y'_L)", "Z_L_p": "N: the same along z_L (Z'_L)",
    "M_L_p": "N m: body's constraint moment on the lower arm about z_L (M'_L), in the side's own coordinate sense",
    "M_Ly_p": "N m: body's constraint moment on the lower arm about y_L (not in the paper; 0 with P on OA), own sense",
    "X_U_p": "N: body's force on the upper arm at its pivot axis, along x_U (X'_U)",
    "Y_U_p": "N: the same along y_U (Y'_U)",
    "M_U": "N m: body's constraint moment on the upper arm about z_U through C, in the side's own coordinate sense",
    "F_S": "N: spring force (66), compression positive (pushes the lower arm at P away from Q)",
    "lower_ball_joint": "N (..., 3): the lower arm's force on the kingpin part at A, xyz of the side",
    "upper_ball_joint": "N (..., 3): the upper arm's force on the kingpin part at B, xyz",
    "tie_rod": "N (..., 3): the tie rod's force on the knuckle arm at H, xyz",
    "spring": "N (..., 3): the spring's force on the lower arm at P, xyz",
    "lower_pivot": "N (..., 3): the body's force on the lower arm at its pivot axis, xyz",
    "upper_pivot": "N (..., 3): the body's force on the upper arm at its pivot axis, xyz",
    "rank": "int: the rank of the 15 x 15 system at the state (15: every member force determined; 0 for a state with "
            "no loads: it did not assemble, or a force given is not finite or too large)",
    "determined": "bool (..., 15): which of UNKNOWNS the balances determine at the state (none for a state with no loads)",
    "pivot_upright": "1: the kingpin part's moment block (X_U, Y_U, F_I about A), det over its columns' lengths",
    "pivot_spring": "1: the spring's lever about the lower arm's axis over |OP|",
    "ok": "bool: every member force determined and finite (the closure assembled, the spindle's force and moments are "
          "finite, the system has full rank)",
    "reason": "str: why not; '' if ok",
}


class Loads(Fields):
    """Member loads: every field an array over the states ((..., 3) for vectors).  ``OUTPUTS[name]``
    (or ``Loads.describe(name)``) gives each field's unit, body and sign convention.  The body-axes vectors
    are computed when first asked for."""

    OUTPUTS = OUTPUTS
    WHAT = "loads output"


def _check_corner(corner: Corner, state):
    """ValueError if ``state`` (a Closure) was solved for a corner other than this one: one whose motion differs
    (its fingerprint; an equal corner built separately is the same one)."""
    solved = getattr(state, "corner", None) if isinstance(state, Closure) else None
    if solved is None or solved is corner or solved.fingerprint == corner.fingerprint:
        return
    raise ValueError(f"state: solved for another geometry ({solved.name!r}) than the one given ({corner.name!r}): "
                     f"their hardpoints, tyre radius, design camber and toe or steering differ; solve the states with "
                     f"closure.solve of the geometry given")


def _corner_of(corner, state) -> Corner:
    """The Corner a call reads: ``corner`` if it is one; the one ``state`` was solved for if ``corner`` is that
    Corner's very hardpoints (the same DoubleWishbone: nothing is built again); else a Corner of ``corner``."""
    solved = getattr(state, "corner", None) if isinstance(state, Closure) else None
    if solved is not None and solved.hardpoints is corner:
        return solved
    return Corner.of(corner)


def _state_arrays(corner: Corner, state):
    _check_corner(corner, state)
    f = state.fields if isinstance(state, Closure) else state
    need = ("theta_L", "phi_L", "theta_oa", "theta_U", "phi_U", "theta_bc", "lam", "theta_K", "alpha", "sigma", "A",
            "B", "H", "I", "K", "P", "side")
    missing = [n for n in need if n not in f]
    if missing:
        raise ValueError(f"state: missing {missing}; pass the result of frontwheel.closure.solve")
    return {n: np.asarray(f[n], dtype=np.float64) for n in need} | {"ok": np.asarray(f.get("ok", True))}


def check_road_forces(*, fz=None, rolling=None, wheel_weight=None, names=None, finite=False):
    """The rule on the road's forces that :func:`spindle_loads` and :func:`corner` apply, and the command line
    too: fz (the tyre load), rolling (the rolling resistance) and wheel_weight are ≥ 0 N; ValueError naming
    the first that is not (``names[argument]`` its name, as the command line names its options), with its
    most negative value.  A value that is not finite is not refused here: in the API it is a state's own
    reason (ok False); with ``finite`` (the command line's rule) it is refused too."""
    for arg, value, what in (("fz", fz, "the tyre's vertical load must be ≥ 0 N (the road pushes, never pulls)"),
                             ("rolling", rolling, None), ("wheel_weight", wheel_weight, None)):
        if value is None:
            continue
        v = np.asarray(value, dtype=np.float64)
        wrong = (v < 0) | ~np.isfinite(v) if finite else v < 0
        if np.any(wrong):
            name = (names or {}).get(arg, arg)
            shown = v[wrong]
            shown = shown[np.argmin(np.where(np.isnan(shown), np.inf, shown))]
            rule = what or f"must be {'a finite force' if finite else 'a force'} ≥ 0 N"
            raise ValueError(f"{name}: {rule}, got {shown:g}")


def spindle_loads(corner: Corner | DoubleWishbone, state, fz, fy=0.0, *, rolling=0.0, camber_thrust=0.0,
                  wheel_weight=0.0):
    """The spindle's force (X_r, Y_r, Z_r) and moments (M_Wx_r, M_Wz_r) on a wheel at rest, from the road's
    forces at the contact centre E (the closure's, one tyre radius below K in the wheel plane), by (34)-(39).

    fz: the road's vertical reaction N [N] (the tyre load, ≥ 0); fy: the cornering force C [N], along the road
    normal to the travel, which is the vehicle's straight ahead whatever the steer (θ_W = 0): along the body's
    y, positive to the vehicle's LEFT on either wheel (a left turn loads both wheels with fy > 0); rolling: the
    rolling resistance R [N], against that travel, ≥ 0; camber_thrust: S_C [N] of (26), (65), along the
    wheel's own lateral axis on the road (normal to the wheel's heading there, α_R: it turns with the steer,
    where fy stays along body y), positive to the vehicle's left; wheel_weight: W_W [N] of the wheel (acting at
    K), ≥ 0.  Each broadcasts with the states; one that is not finite makes its state's loads NaN, and
    :func:`solve` says so (ok False).  The road is the body's xy plane (no roll, no pitch), the travel straight
    ahead (θ_W = 0), the tyre rigid (Δ = 0, r_e = r) and the forces act at E itself (d'' = d''' = d* = 0);
    no accelerations, no gyroscopic moment.  Returns {name: array}: X_r, Y_r, Z_r [N] and M_Wx_r, M_Wz_r
    [N m], wheel axes (4), the moments in the side's own coordinate sense, as ``member_loads`` takes them.

    The wheel turns freely on its bearing: the road force's moment about the spin axis is the wheel's to take,
    (38), and no member carries it (the spindle's moments are about x_r and z_r alone); a drive or brake torque
    reacted by the upright is another load, not this one.  It is not small on a steered wheel: fy and R, along
    the body's y and x, have parts along the wheel's heading (fy sin α_R, R cos α_R), and their moment about the
    spin axis through K is about the tyre radius times those.  With fy = 3 kN (fz = 3300 N, R = 0) over ±80 mm
    of wheel travel it is up to 224 N m on the Sedan with up to 20 mm of rack (13.2° of steer) and 450 N m on
    the HMMWV with up to 20° of Pitman arm (18.7° of steer; 1137 N m at its 50° limit), on either wheel."""
    check_road_forces(fz=fz, rolling=rolling, wheel_weight=wheel_weight)
    corner = _corner_of(corner, state)
    s = _state_arrays(corner, state)
    u, alpha, sigma = s["side"], s["alpha"], s["sigma"]
    zero = np.zeros_like(alpha)
    m = fw.wheel_from_road(alpha, sigma, zero, zero, u)
    gravity = G * m[..., :, 2]  # a* of (34)-(36) at rest: +g along the road normal, in wheel axes
    alpha_R = fw.ground_steer_angle(alpha, sigma, zero, zero, u)
    N, C, R, S = (np.broadcast_to(np.asarray(v, dtype=np.float64), alpha.shape) for v in (fz, fy, rolling, camber_thrust))
    with np.errstate(invalid="ignore", over="ignore"):  # (a force not finite: NaN, the state's own reason in solve)
        force = fw.spindle_force(wheel_weight, G, gravity[..., 0], gravity[..., 1], gravity[..., 2], 0.0, 1.0, N, C, R,
                                 S, alpha, sigma, zero, zero, zero, alpha_R, u)
        moment = fw.spindle_moments(zero, zero, N, C, R, S, alpha, sigma, zero, zero, zero, alpha_R, zero, zero, zero,
                                    zero, corner.hardpoints.wheel_radius, 1.0, zero, zero, zero, zero, zero, zero, u)
    # each its own contiguous array, as member_loads reads them fastest
    return {n: np.array(v, order="C") for n, v in (("X_r", force[..., 0]), ("Y_r", force[..., 1]),
                                                    ("Z_r", force[..., 2]), ("M_Wx_r", moment[..., 0]),
                                                    ("M_Wz_r", moment[..., 1]))}


def solve(corner: Corner | DoubleWishbone, state, forces) -> Loads:
    """The member loads at every state.

    corner: the corner the states were solved for, a :class:`frontwheel.model.Corner` (or a DoubleWishbone, made one
    for the call); state: the result of :func:`frontwheel.closure.solve` (a state solved for another corner is a
    ValueError: the Closure carries its own, compared by fingerprint; a plain mapping of its fields is taken as
    solved for this one);
    forces: {X_r, Y_r, Z_r, M_Wx_r, M_Wz_r} the spindle's force [N] and moments [N m] on the wheel in wheel
    axes (the moments in the side's own coordinate sense), arrays broadcasting with the states (from
    :func:`spindle_loads`, or from (34)-(39) of a manoeuvre)."""
    corner = _corner_of(corner, state)
    d, s = corner.paper, _state_arrays(corner, state)
    missing = [n for n in ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r") if n not in forces]
    if missing:
        raise ValueError(f"forces: missing {missing} (the spindle's force and moments on the wheel)")
    given = np.broadcast_shapes(s["alpha"].shape, *(np.shape(forces[n]) for n in ("X_r", "Y_r", "Z_r", "M_Wx_r",
                                                                                      "M_Wz_r")))
    shape = given or (1,)  # a single state is solved as one of one
    # the body's points C and Q broadcast (the kernel reads them once per call, the contiguous inputs where they lie)
    q = np.broadcast_to(d.points["q"], shape + (3,))
    c = np.broadcast_to(d.c, shape + (3,))
    points = {"A", "B", "H", "I", "K", "P"}
    s = {k: np.broadcast_to(v, shape + ((3,) if k in points else ())) for k, v in s.items()}
    args = (s["theta_L"], s["phi_L"], s["theta_oa"], s["theta_U"], s["phi_U"], s["theta_bc"], s["lam"], s["theta_K"],
            s["alpha"], s["sigma"], s["A"], s["B"], c, s["H"], s["I"], s["K"], s["P"], q,
            *(np.broadcast_to(np.asarray(forces[n], dtype=np.float64), shape)
              for n in ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r")), s["side"])
    with np.errstate(all="ignore"):
        solved = fw.member_loads(*args)
        # two passes over the kernel's rows: every output finite (so is their sum, but where it overflows: those
        # states are looked at again; a NaN or an infinity anywhere makes the sum NaN or infinite), and the
        # smaller pivot
        finite = np.isfinite(solved @ np.ones(solved.shape[-1]))
    x, up2, sp2 = solved[..., :15], solved[..., 15], solved[..., 16]  # (the kernel's pivots are squared)
    rank = np.full(shape, 15, dtype=np.int64)
    reasons, determined = {}, {}  # the states not of full rank: index -> why, which unknowns are determined
    none = {}  # the states with no loads at all: index -> why
    given_finite = np.ones(shape, dtype=bool)  # the spindle's force and moments, where an output is not
    if not finite.all():
        k = np.nonzero(~finite)
        finite[k] = np.isfinite(solved[k]).all(axis=-1)  # (a sum that overflowed)
        given_finite[k] = np.isfinite(np.stack([a[k] for a in args[-6:-1]], axis=-1)).all(axis=-1)
    singular = np.minimum(up2, sp2) < RANK_TOLERANCE ** 2  # (False where a pivot is NaN)
    for idx in zip(*np.nonzero(singular & given_finite)):
        if np.isfinite(up2[idx] + sp2[idx]):
            reasons[idx], determined[idx] = _singular_state(args, idx, x, rank)
    names = ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r")
    for idx in zip(*np.nonzero(~finite & ~singular)):  # no loads: why
        if not (s["ok"][idx] and np.isfinite(up2[idx] + sp2[idx])):
            none[idx] = "the state did not assemble (see the closure's reason)"
        elif not given_finite[idx]:
            none[idx] = ("the spindle's force or moments on the wheel are not finite: " +
                         ", ".join(f"{n} = {a[idx]:g}" for n, a in zip(names, args[-6:-1]) if not np.isfinite(a[idx])))
        else:
            none[idx] = ("a member force is beyond the range of a double: the spindle's force and moments given are "
                         "too large")
    bad = ~s["ok"]
    if bad.any():
        for idx in zip(*np.nonzero(bad)):
            none[idx] = "the state did not assemble (see the closure's reason)"
    for idx, why in none.items():
        x[idx] = np.nan
        rank[idx] = 0
        reasons[idx] = why
        determined[idx] = np.zeros(15, dtype=bool)
    ok = (rank == 15) & finite if reasons else finite
    out = {n: x[..., j] for j, n in enumerate(UNKNOWNS)}
    out.update(rank=rank, ok=ok)
    one = (lambda v: v[0]) if given == () else (lambda v: v)  # noqa: E731

    def why():
        out = np.full(shape, "", dtype=object)
        for idx, text in reasons.items():
            out[idx] = text
        return one(out)

    def which_determined():
        out = np.ones(shape + (15,), dtype=bool)
        for idx, mask in determined.items():
            out[idx] = mask
        return one(out)


    def frame(which):
        return lambda: (fw.lower_arm_frame(s["theta_L"], s["phi_L"], s["theta_oa"]) if which == "L"
                        else fw.upper_arm_frame(s["theta_U"], s["phi_U"], s["theta_bc"]))

    def in_body(which, cols):
        return lambda: one(np.einsum("...ji,...j->...i", frame(which)()[..., :len(cols), :], x[..., cols]))

    lazy = dict(reason=why, pivot_upright=lambda: one(np.sqrt(up2)), pivot_spring=lambda: one(np.sqrt(sp2)),
                determined=which_determined, lower_ball_joint=in_body("L", [0, 1, 2]), upper_ball_joint=in_body("U", [3, 4]),
                tie_rod=lambda: one(x[..., 5, None] * unit(s["I"] - s["H"])),
                spring=lambda: one(-x[..., 14, None] * unit(q - s["P"])),
                lower_pivot=in_body("L", [6, 7, 8]), upper_pivot=in_body("U", [11, 12]))
    return Loads({k: one(v) for k, v in out.items()}, corner, lazy)


def _singular_state(args, idx, x, rank):
    """One singular state: its rank from the system's singular values, NaN for every member force the
    balances leave free, and for all of them if the balances cannot hold (the loads move the linkage)."""
    pick = [a[idx] for a in args]
    system = np.asarray(fw.loads_system(*pick), dtype=np.float64)
    A, rhs = system[:, :15], system[:, 15]
    scale = np.linalg.norm(A, axis=0)
    scale[scale == 0] = 1.0
    As = A / scale
    _, sv, vt = np.linalg.svd(As)
    r = int(np.sum(sv > RANK_TOLERANCE * sv[0]))
    null = vt[r:]
    free = np.any(np.abs(null) > 1e-6, axis=0) if null.size else np.zeros(15, dtype=bool)
    sol, *_ = np.linalg.lstsq(As, rhs, rcond=RANK_TOLERANCE)
    residual = np.linalg.norm(As @ sol - rhs)
    rank[idx] = r
    names = ", ".join(n for n, f in zip(UNKNOWNS, free) if f)
    if residual > 1e-9 * max(1.0, np.linalg.norm(rhs)):
        x[idx] = np.nan
        return (f"no static equilibrium: the system has rank {r} and the loads are not in its range (they would "
                f"move the linkage); free: {names}"), np.zeros(15, dtype=bool)
    value = sol / scale
    value[free] = np.nan
    x[idx] = value
    return f"rank {r}: the balances leave {names} undetermined", ~free


def corner(corner: Corner | DoubleWishbone, fz, fy=0.0, steering=0.0, side=1.0, *, spring_rate=None, free_length=None,
           rolling=0.0, camber_thrust=0.0, wheel_weight=0.0, tolerance=1e-9, max_iterations=50):
    """The quasi-static corner: the wheel travel at which the spring law (66), F_S = k_S δ (at rest,
    δ̇ = 0), carries the tyre load fz [N] with the lateral force fy [N] (left positive), and every member
    force there.

    spring_rate: k_S [N/m] (default: the corner's, ``corner.spring``, its file's); free_length: l_S(0) [m] (default
    the corner's); each within the bounds a geometry's are held to (``geometry.LIMITS``), or a ValueError.  fz,
    rolling and wheel_weight ≥ 0 (:func:`check_road_forces`); tolerance > 0; max_iterations ≥ 1.  Every input
    broadcasts as the states' shape; scalars give scalars.  Returns (closure state, Loads) at the travel
    found; each state's travel is in the state's ``wheel_travel``.

    Newton's method on the travel from the design pose, the derivative from the closure's generated Jacobian
    (dl_S/d travel) with the spring rate; an iterate that does not assemble is taken back halfway to the last
    one that did (each such step one of the iterations); converged when the spring's force and the force the
    balances ask of it agree to ``tolerance`` relative.  A state that is not ok says why, in ``reason``:

    * an input that is not finite (named), the state NaN;
    * a load beyond what the linkage can carry with this spring: the spring law's peak over the stroke that
      assembles (the tyre load it carries at each travel, with the state's fy, steering and side, on the
      stretch of the stroke around the design pose where more load asks more of the spring), in newtons,
      with the travel where it peaks; or a load below the least it carries there (the spring would push the
      wheel past its rebound);
    * not converged in max_iterations iterations, with how far from it the last iterate is;
    * the state's own reason where the corner does not assemble at this steering, or its balances do not
      determine the spring's force.

    A state that is not ok is returned at its last iterate that assembled (NaN if none did)."""
    c = Corner.of(corner)
    k = c.spring.rate if spring_rate is None else spring_rate
    l0 = c.spring.free_length if free_length is None else free_length
    if k is None or l0 is None:
        raise ValueError("the spring law needs a spring rate and a free length: give spring_rate= (N/m) and "
                         "free_length= (m), the geometry has " + ("neither" if k is None and l0 is None else
                                                                   "no rate" if k is None else "no free length"))
    for name, v, (lo, hi), unit in (("spring_rate", k, LIMITS["spring_rate"], "N/m"),
                                    ("free_length", l0, (LIMITS["min_link"], LIMITS["max_link"]), "m")):
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or not lo <= v <= hi:
            raise ValueError(f"{name} must be a number from {lo:g} to {hi:g} {unit} (a real spring's), not {v!r}")
    if not (isinstance(tolerance, (int, float, np.integer, np.floating)) and 0 < tolerance < 1):
        raise ValueError(f"tolerance must be a relative tolerance between 0 and 1, not {tolerance!r}")
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, (int, np.integer)) or max_iterations < 1:
        raise ValueError(f"max_iterations must be a whole number of iterations, at least 1, not {max_iterations!r}")
    check_road_forces(fz=fz, rolling=rolling, wheel_weight=wheel_weight)
    inputs = dict(fz=fz, fy=fy, steering=steering, side=side, rolling=rolling, camber_thrust=camber_thrust,
                  wheel_weight=wheel_weight)
    given = dict(zip(inputs, np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in inputs.values()))))
    inputs = {n: np.atleast_1d(v) for n, v in given.items()}  # (a single state solved as one of one)
    fz = inputs["fz"]
    shape = fz.shape
    not_finite = np.zeros(shape, dtype=bool)
    for v in inputs.values():
        not_finite |= ~np.isfinite(v)

    def settle(travel, v=inputs):
        st = closure.solve(c, travel, v["steering"], v["side"])
        ld = solve(c, st, spindle_loads(c, st, v["fz"], v["fy"], rolling=v["rolling"], camber_thrust=v["camber_thrust"],
                                        wheel_weight=v["wheel_weight"]))
        push = k * (l0 - np.asarray(st.spring_length))
        return st, ld, np.asarray(ld.F_S), push

    travel = np.where(not_finite, np.nan, 0.0)
    good = np.full(shape, np.nan)  # the last iterate that assembled, and what the balances asked there
    good_need = np.full(shape, np.nan)
    done = np.zeros(shape, dtype=bool)
    dead = not_finite.copy()  # the states that cannot go on: an input not finite, no state to go from
    for _ in range(max_iterations):
        st, ld, need, push = settle(travel)
        err = need - push
        assembled = np.asarray(ld.ok)
        done = assembled & (np.abs(err) <= tolerance * np.maximum(np.abs(need), 1.0))
        dead |= ~assembled & np.isnan(good)
        if np.all(done | dead):
            break
        # d(err)/d(travel) = d(need)/d(travel) - d(push)/d(travel): the spring's part k dl_S/d(travel) from the
        # closure's Jacobian, the balances' own from this iterate and the last that assembled, taken where the
        # sum has the spring's sign and at least a tenth of its size (near the peak of what the linkage carries
        # the two cancel, and past it they change sign: there the spring's part alone)
        with np.errstate(divide="ignore", invalid="ignore"):
            spring = k * np.asarray(st.spring_rate)
            slope = spring + (need - good_need) / (travel - good)
            slope = np.where(np.isfinite(slope) & (slope <= 0.1 * spring), slope, spring)
            step = err / slope
        good_need = np.where(assembled, need, good_need)
        good = np.where(assembled, travel, good)
        travel = np.where(done | dead, travel, np.where(assembled, travel - step, (travel + good) / 2))
    ok = done & ~dead
    final = np.where(ok | np.isnan(good), travel, good)
    if not np.array_equal(final, travel, equal_nan=True):  # a state not ok: at its last iterate that assembled
        st, ld, need, push = settle(final)
    reason = np.full(shape, "", dtype=object)
    closure_reason, loads_reason = np.asarray(st.reason), np.asarray(ld.reason)
    wrong = ~ok & ~dead
    for idx in zip(*np.nonzero(not_finite)):
        names = ", ".join(f"{n} = {v[idx]:g}" for n, v in inputs.items() if not np.isfinite(v[idx]))
        reason[idx] = f"an input is not finite: {names}"
    for idx in zip(*np.nonzero(dead & ~not_finite)):
        reason[idx] = (f"the corner does not assemble at this steering: {closure_reason[idx]}" if not np.asarray(st.ok)[idx]
                       else f"the balances do not give the spring's force: {loads_reason[idx]}")
    if wrong.any():
        reach = _carried_range(c, k, l0, {n: v[wrong] for n, v in inputs.items() if n != "fz"})
        for j, idx in enumerate(zip(*np.nonzero(wrong))):
            most, at_most, least, at_least, lo, hi = reach[j]
            stroke = (f"the spring law's peak over the stroke that assembles, {1e3 * lo:.0f} to {1e3 * hi:.0f} mm of "
                      f"wheel travel, with this fy, steering and side")
            if np.isfinite(most) and fz[idx] > most:
                reason[idx] = (f"the load fz = {fz[idx]:.0f} N is more than the linkage can carry with this spring: at "
                               f"most {most:.0f} N, at {1e3 * at_most:.0f} mm of wheel travel ({stroke})")
            elif np.isfinite(least) and fz[idx] < least:
                reason[idx] = (f"the load fz = {fz[idx]:.0f} N is less than the linkage carries with this spring: at "
                               f"least {least:.0f} N, at {1e3 * at_least:.0f} mm of wheel travel (the spring would push "
                               f"the wheel past the stroke that assembles, {1e3 * lo:.0f} to {1e3 * hi:.0f} mm)")
            else:
                reason[idx] = (f"not converged in {max_iterations} iterations: at {1e3 * final[idx]:.1f} mm of wheel "
                               f"travel the spring gives {push[idx]:.0f} N and the balances ask {need[idx]:.0f} N of it "
                               f"(give max_iterations= more)")
    if given["fz"].shape == ():  # scalars in, scalars out
        st, ld, _, _ = settle(final[0], given)
        ok, reason = ok[0], reason[0]
    ld._set("ok", ok)
    ld._set("reason", reason)
    return st, ld


# the carried-load curve: its grid's spacing over the corner's reach
CARRIED_STEP = 1e-3  # m


def _carried_range(corner: Corner, k, l0, cases):
    """For each case (its fy, steering, side, rolling, camber_thrust, wheel_weight: arrays (m,)), the tyre load
    the spring law carries at each wheel travel of a grid over the corner's reach, on the stretch around the
    design pose that assembles and is regular (more tyre load asks more of the spring, which compresses in
    bump): its largest and least values with their travels (the peak found to second order between the grid's
    points), and the stretch's ends.  Returns (m, 6): most, its travel, least, its travel, lo, hi (NaN where
    the design travel itself is not regular).  The balances are linear in fz, so one solve at fz = 0 and one
    at fz = 1 give the load carried at every travel: fz = (k (l0 - l_S) - F_S(0)) / (F_S(1) - F_S(0))."""
    d = corner.paper
    reach = d.l_L + float(np.linalg.norm(d.points["k"] - d.points["a"]))  # |K - O| at most: the wheel centre's
    low, high = -reach - d.points["k"][2], reach - d.points["k"][2]  # travel within these, whatever the linkage
    t = CARRIED_STEP * np.arange(np.ceil(low / CARRIED_STEP), np.floor(high / CARRIED_STEP) + 1)
    keys = np.stack([cases[n] for n in ("fy", "steering", "side", "rolling", "camber_thrust", "wheel_weight")], -1)
    unique, which = np.unique(keys, axis=0, return_inverse=True)
    out = np.full((len(unique), 6), np.nan)
    zero = int(np.argmin(np.abs(t)))
    for c, (fy, steering, side, rolling, camber_thrust, wheel_weight) in enumerate(unique):
        st = closure.solve(corner, t, steering, side)
        road = dict(rolling=rolling, camber_thrust=camber_thrust, wheel_weight=wheel_weight)
        n0 = np.asarray(solve(corner, st, spindle_loads(corner, st, 0.0, fy, **road)).F_S)
        n1 = np.asarray(solve(corner, st, spindle_loads(corner, st, 1.0, fy, **road)).F_S) - n0
        with np.errstate(invalid="ignore", divide="ignore"):
            regular = np.asarray(st.ok) & (n1 > 0) & (np.asarray(st.motion_ratio) > 0)
            carried = (k * (l0 - np.asarray(st.spring_length)) - n0) / n1
        if not regular[zero]:
            continue
        stops = np.flatnonzero(~regular)
        a = stops[stops < zero].max(initial=-1) + 1
        b = stops[stops > zero].min(initial=t.size) - 1
        f = carried[a:b + 1]
        out[c, 4:] = t[a], t[b]
        for col, j in ((0, int(np.argmax(f))), (2, int(np.argmin(f)))):
            value, at = f[j], t[a + j]
            if 0 < j < f.size - 1:  # a parabola through the grid's three points about the extreme
                curve = f[j - 1] - 2 * f[j] + f[j + 1]
                if curve != 0:
                    value = f[j] - (f[j - 1] - f[j + 1]) ** 2 / (8 * curve)
                    at = t[a + j] + CARRIED_STEP * (f[j - 1] - f[j + 1]) / (2 * curve)
            out[c, col:col + 2] = value, at
    return out[which.ravel()]
