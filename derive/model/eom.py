"""The equations of motion of one wheel system, body fixed: M(q) q̈ = f(q, q̇, road), two ways.

The freedoms are the linkage's (the wheel travel: the wheel centre's height z_k in xyz, the closure's own travel
input; with ``steering=True`` the upright's rotation α_K about the kingpin too, the tie rod compliant) and the
wheel's spin φ_W on its bearing (about the spindle's outward unit vector s, right-handed in space).  The closure
(``derive.model.closure``) holds the paper's three angles x = (θ_oa, θ_bc, α_K) to the travel through its residual
r(x, z_k) = (z_K - z_k, |AB| - l_B, |HI| - l_I): the dependent rates and accelerations are

    J ẋ = e_1 ż_k,   J ẍ = e_1 z̈_k - (∂(J ẋ)/∂x) ẋ      (J = ∂r/∂x, the closure's Jacobian; e_1 = (1, 0, 0))

so ẋ = G ż_k with G = J⁻¹ e_1, and ẍ = G z̈_k + h with h = -J⁻¹ (∂(J ẋ)/∂x) ẋ (with the
steering free J's last row is (0, 0, 1) and the right side (e_1, e_3) (ż_k, α̇_K)).  J and ∂²r/∂x²
are placeholders (J_ij, H_ijk) whose values are the closure's derivatives; ``kernel_program`` solves for G and h
by Cramer's rule, as ``closure.newton_step`` does, in the straight-line program.

The wheel is the only body with mass (W_W/g, J_W about the spindle, J'_W about a diameter, (34)-(39)); the
kingpin part and the arms are massless (§4.3, §4.4).  The loads on the wheel: gravity -W_W z at K; the spindle's
force and moment (the unknowns X_r, Y_r, Z_r, M_Wx_r, M_Wz_r of (34)-(39)); the road's normal force
N = max(0, k_Tv Δ_v + c_Tv Δ̇_v) along z at the contact centre E (one tyre radius below K in the wheel plane),
Δ_v = z_road - z_E the tyre's radial deflection (28) over the road's height under E.  The spring and damper act
between P (on the lower arm) and Q (on the body) along PQ (19): F_S = k_S (l_S(0) - l_S) - c_S l̇_S, compression
positive ((66), with the damper on the same line).  No slip angle: no side force, no rolling resistance (N has no
moment about the spin axis: E - K lies in the plane of s and z).

Way 1, the paper's balances (``wheel_balance``): the wheel's Newton-Euler equations, (34)-(36) for the
translation, m a_K = gravity + N z + F_spindle, and (37)-(39) for the rotation about K, dH/dt = (E - K) × N z +
M_spindle, with the exact rate of the angular momentum H = J'_W Ω + (J_W - J'_W)(s·Ω) s (Ω = the upright's angular
velocity + φ̇_W s; the paper's gyroscopic moments (41)-(48) are the part of dH/dt its (37)-(39) write apart).
Their spin component, s · M_spindle = 0 (the free bearing: (38)), is the spin equation; the rest is the spindle's
load on the massless linkage, whose balances (49)-(62) (``derive.model.loads``, the member-load system) ask a
spring force F_S of it, and (66) says what the spring gives: F_S(balances) = k_S δ + c_S δ̇ is the travel
equation.  Both are linear in (z̈_k, φ̈_W).

Way 2, Lagrange (``lagrangian``): T = ½ (W_W/g) |v_K|² + ½ Ωᵀ I_W Ω, V = ½ k_S (l_S - l_S(0))² + ½ k_Tv Δ_v² (in
contact) + W_W z_K, the Rayleigh function D = ½ c_S l̇_S² + ½ c_Tv Δ̇_v², in the redundant coordinates x and φ_W;
Lagrange's equations there, E_x = d/dt ∂T/∂ẋ - ∂T/∂x + ∂V/∂x + ∂D/∂ẋ, hold up to the constraint forces (∂r/∂x)ᵀ λ
of the kingpin's and the tie rod's lengths; projected on the mechanism's direction G (which those constraints'
rows of J annihilate) they are Lagrange's equation of the travel coordinate, Gᵀ E_x = 0, exactly (the constraints
are holonomic and x(z_k) has ∂x/∂z_k = G).

The balances and the Lagrangian are written in a few functions of x (the primitives, below: a symbol each, and one
for each of their derivatives), so that they stay small; ``closure_values`` gives the primitives' closure
expressions.  Only the left corner (u = +1) is built here: the kernels take the side, and the right corner is its
mirror image.
"""
from __future__ import annotations

import functools

import sympy

from derive import dag
from derive.model import closure, frames
from derive.model.geometry import distance, point
from derive.symbols import sym

X = closure.UNKNOWNS                                                           # θ_oa, θ_bc, α_K
XD = (sym("theta_oa_dot"), sym("theta_bc_dot"), sym("alpha_K_dot"))
XDD = (sym("theta_oa_dd"), sym("theta_bc_dd"), sym("alpha_K_dd"))
PHI_D, PHI_DD = sym("phi_W_dot"), sym("phi_W_dd")
Z_K, Z_ROAD, Z_ROAD_D = sym("z_k"), sym("z_road"), sym("z_road_dot")
W_W, G_ACC, J_W, J_W_P = sym("W_W"), sym("g"), sym("J_W"), sym("J_W_p")
K_S, C_S, L_S0, K_T, C_T = sym("k_S"), sym("c_S"), sym("l_s0"), sym("k_Tv"), sym("c_Tv")
Z_HAT = sympy.Matrix([0, 0, 1])


def dt(expr):
    """The total time derivative of an expression of x, ẋ, φ̇_W, the road's height and the primitives (and their
    derivatives) in x: ∂/∂x ẋ + ∂/∂ẋ ẍ + ∂/∂φ̇_W φ̈_W + ∂/∂z_road ż_road (the spin angle itself enters nothing)."""
    seeds = dict(_RATE)
    for s in dag.free_symbols(expr) & _OF.keys():
        seeds[s] = sum((_derivative(s, x) * xd for x, xd in zip(X, XD)), sympy.S.Zero)
    return dag.diff(expr, seeds)


def partial(expr, x):
    """∂expr/∂x for an angle x of x, through the primitives and their derivatives (the rates held)."""
    seeds = {x: sympy.S.One, **{s: _derivative(s, x) for s in dag.free_symbols(expr) & _OF.keys()}}
    return dag.diff(expr, seeds)


def _vee(m):
    """The axial vector of a skew-symmetric 3 × 3 matrix."""
    return sympy.Matrix([m[2, 1], m[0, 2], m[1, 0]])


# --- the primitives: the few functions of x the motion is made of --------------------------------------------------
#
# The derivations below are written in a few functions of x (``PRIMITIVES``): the upright's rotation R(x)
# (upright -> body, its columns the upright's axes in xyz), the lower ball joint A(θ_oa) and the spring's length
# l_S(θ_oa) (P is fixed in the lower arm, Q in the body).  Everything the wheel needs follows from them and
# constants of the upright: K = A + R k_u, s = R s_u (closure.upright_points), E = K + r (s_z s - z)/√(1 - s_z²)
# (closure.wheel_points).  So the balances and the Lagrangian are small expressions in the primitives and their
# derivatives, which ``kernel_program`` takes by forward differentiation of the closure's own expressions.  Each
# primitive is a plain symbol p_<name>, each of its derivatives d_<name>_<indices of the angles, in x's order> (the
# mixed ones symmetric), and ``dt`` and ``partial`` differentiate through them: SymPy's own calculus of undefined
# functions costs several times as much for the same result.

_RATE = {**dict(zip(X, XD)), **dict(zip(XD, XDD)), PHI_D: PHI_DD, Z_ROAD: Z_ROAD_D}
_DEPENDS = {}  # primitive -> the angles it is a function of
_OF = {}  # primitive or derivative symbol -> (its primitive, the angles it is differentiated by, in x's order)


def _primitive(name, depends):
    p = sympy.Symbol("p_" + name, real=True)
    _DEPENDS[p], _OF[p] = depends, (p, ())
    return p


def _derivative(s, x):
    """∂s/∂x of a primitive or derivative symbol s: the next derivative's symbol, or 0."""
    prim, vs = _OF[s]
    if x not in _DEPENDS[prim]:
        return sympy.S.Zero
    vs = tuple(sorted((*vs, x), key=X.index))
    d = sympy.Symbol("d_" + prim.name[2:] + "_" + "".join(str(X.index(v)) for v in vs), real=True)
    _OF.setdefault(d, (prim, vs))
    return d


R_FN = sympy.Matrix(3, 3, lambda i, j: _primitive(f"R{i}{j}", X))
A_FN = sympy.Matrix([_primitive(f"A{c}", X[:1]) for c in "xyz"])
LS_FN = _primitive("l_S", X[:1])
LHI_FN = _primitive("l_HI", X)  # the tie rod's length |HI|, for a compliant tie rod
PRIMITIVES = (*R_FN, *A_FN, LS_FN, LHI_FN)
K_I, L_I = sym("k_I"), sym("l_I")


class contact(sympy.Function):
    """max(0, y): the tyre pushes, never pulls.  Printed quiet and NaN-preserving (C99's isgreater and isnan: no
    floating-point flag for a NaN, which C's fmax would also drop); its derivative is ``contact_step``."""

    nargs = 1
    is_real = True

    def fdiff(self, argindex=1):
        return contact_step(self.args[0])

    def _ccode(self, printer):
        y = printer._print(self.args[0])
        return f"((isgreater({y}, 0.0) || isnan({y})) ? {y} : 0.0)"

    def _numpycode(self, printer):
        y = printer._print(self.args[0])
        return f"numpy.where(numpy.greater({y}, 0.0) | numpy.isnan({y}), {y}, 0.0)"

    def _mpmathcode(self, printer):
        y = printer._print(self.args[0])
        return f"({y} if not ({y} <= 0) else mpmath.mpf(0))"


class contact_step(sympy.Function):
    """d max(0, y)/dy: 1 where y > 0, 0 where y <= 0, NaN for NaN (quiet)."""

    nargs = 1
    is_real = True

    def fdiff(self, argindex=1):
        return sympy.S.Zero

    def _ccode(self, printer):
        y = printer._print(self.args[0])
        return f"(isgreater({y}, 0.0) ? 1.0 : (isnan({y}) ? {y} : 0.0))"

    def _numpycode(self, printer):
        y = printer._print(self.args[0])
        return f"numpy.where(numpy.isnan({y}), {y}, numpy.where(numpy.greater({y}, 0.0), 1.0, 0.0))"

    def _mpmathcode(self, printer):
        y = printer._print(self.args[0])
        return f"(mpmath.mpf(1) if {y} > 0 else (mpmath.mpf(0) if {y} <= 0 else {y}))"


def upright_constants():
    """(k_u, s_u): the wheel centre K - A and the spindle s in the upright's own axes (closure.upright_points)."""
    eps, l_J, l_K, d_JK = sym("eps"), sym("l_J"), sym("l_K"), sym("d_JK")
    return (sympy.Matrix([d_JK, l_K * sympy.sin(eps), l_J - l_K * sympy.cos(eps)]),
            sympy.Matrix([0, sympy.sin(eps), -sympy.cos(eps)]))


def wheel_kinematics():
    """K, s, E, the wheel's angular velocity Ω = ω_u + φ̇_W s (ω_u the axial vector of Ṙ Rᵀ) and v_K, in xyz, in the
    primitives."""
    k_u, s_u = upright_constants()
    k = A_FN + R_FN * k_u
    s = R_FN * s_u
    e = k + sym("r") * (s[2] * s - Z_HAT) / sympy.sqrt(1 - s[2] ** 2)
    omega = _vee(dt(R_FN) * R_FN.T) + PHI_D * s
    return dict(K=k, s=s, E=e, omega=omega, v_K=dt(k))


def _inertia(s):
    """The wheel's inertia tensor in xyz: J_W about its spindle s, J'_W about every diameter."""
    return J_W_P * sympy.eye(3) + (J_W - J_W_P) * s * s.T


def tyre_deflection():
    """(Δ_v, Δ̇_v): the tyre's radial deflection z_road - z_E [m] and its rate."""
    d = Z_ROAD - wheel_kinematics()["E"][2]
    return d, dt(d)


def spring():
    """(F_S, l_S, l̇_S): the spring-damper's force along PQ, compression positive ((66), the damper on the same line
    (19)): k_S (l_S(0) - l_S) - c_S l̇_S [N], its length [m] and rate [m/s]."""
    return K_S * (L_S0 - LS_FN) - C_S * dt(LS_FN), LS_FN, dt(LS_FN)


def tie_rod():
    """(F_I, V_I): a compliant tie rod's force along HI, tension positive (it pulls H towards I, as the member loads'
    F_I), k_I (|HI| - l_I) [N], l_I its length at the design pose, and its energy ½ k_I (|HI| - l_I)² [J]."""
    return K_I * (LHI_FN - L_I), K_I * (LHI_FN - L_I) ** 2 / 2


def energy():
    """(T, V, V_T): the wheel's kinetic energy, the potential of the spring and gravity, and the tyre's in contact,
    ½ k_Tv Δ_v² [J] (the caller drops it off the road)."""
    w = wheel_kinematics()
    t = (W_W / G_ACC) * (w["v_K"].T * w["v_K"])[0] / 2 + (w["omega"].T * _inertia(w["s"]) * w["omega"])[0] / 2
    d_v, _ = tyre_deflection()
    return t, K_S * (LS_FN - L_S0) ** 2 / 2 + W_W * w["K"][2], K_T * d_v ** 2 / 2


@functools.lru_cache(maxsize=None)
def wheel_balance():
    """The wheel's Newton-Euler balances (34)-(39), solved for the spindle's load on the wheel, in xyz: (F, M), the
    spindle's force [N] and its moment about K [N m], in x, ẋ, ẍ, φ̇_W, φ̈_W and N (the road's normal force, the
    symbol ``N``):

        F = (W_W/g) dv_K/dt + W_W z - N z            (34)-(36): m a_K = F + N z - W_W z
        M = dH/dt - (E - K) × N z,  H = I_W Ω        (37)-(39), about K, with every gyroscopic term

    The spin equation is s · M = 0 (38); the rest of (F, M) is what the linkage carries."""
    w = wheel_kinematics()
    n = sym("N")
    force = (W_W / G_ACC) * dt(w["v_K"]) + W_W * Z_HAT - n * Z_HAT
    moment = dt(_inertia(w["s"]) * w["omega"]) - (w["E"] - w["K"]).cross(n * Z_HAT)
    return force, moment


@functools.lru_cache(maxsize=None)
def lagrangian():
    """Lagrange's equations in the redundant coordinates x and φ_W, before the projection on the mechanism:
    (E_x (3,), T_x (3,), E_φ).  E_x = d/dt ∂T/∂ẋ - ∂T/∂x + ∂V/∂x + ∂D/∂ẋ of everything but the tyre; T_x = ∂V_T/∂x
    + ∂D_T/∂ẋ, the tyre's part (= -N ∂z_E/∂x with N = k_Tv Δ_v + c_Tv Δ̇_v: the caller adds it where N > 0, the tyre
    on the road and pushing); E_φ = d/dt ∂T/∂φ̇_W (φ_W is cyclic and has no generalised force).  T, V, D as the
    module's docstring."""
    t, v, v_tyre = energy()
    d_v, d_v_dot = tyre_deflection()
    rayleigh = C_S * dt(LS_FN) ** 2 / 2
    rayleigh_tyre = C_T * d_v_dot ** 2 / 2
    rates = lambda f: sympy.Matrix([dag.diff(f, c) for c in XD])  # noqa: E731
    angles = lambda f: sympy.Matrix([partial(f, c) for c in X])  # noqa: E731
    e_x = dt(rates(t)) - angles(t) + angles(v) + rates(rayleigh)
    t_x = angles(v_tyre) + rates(rayleigh_tyre)
    return e_x, t_x, dt(t.diff(PHI_D))


# --- the primitives' values and derivatives, from the closure's expressions ----------------------------------------

def closure_values():
    """({primitive: its expression from the closure}, the closure's residual r(x, z_k) (3,)), in x and the geometry."""
    a, b = closure.ball_joints()
    rot = closure.upright_frame(a, b).T
    p = frames.lower_arm_frame().T * point("p_L")
    h = closure.upright_points()[2]
    exprs = dict(zip(PRIMITIVES, (*rot, *a, distance(p, point("q")), distance(point("i"), h))))
    return exprs, closure.residual("wheel")


def stands_for(exprs):
    """{symbol: (the primitive, the angles of x it is differentiated by, in order)} of every primitive and derivative
    symbol in ``exprs``."""
    found = set()
    for e in exprs:
        found |= e.free_symbols & _OF.keys()
    return {s: _OF[s] for s in sorted(found, key=sympy.default_sort_key)}


# --- Lagrange's equations, linear in the accelerations ------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def equations_of_motion(steering=False):
    """(a, b, stands): Lagrange's equations of the wheel system in the redundant coordinates, E = a (ẍ, φ̈_W) + b
    (4 rows: x's three, then φ_W's), as SymPy matrices (a 4 × 4, b 4 × 1) in ẋ, φ̇_W, z_road, ż_road, the parameters
    and the symbols of the primitives and their derivatives.  ``stands``:
    {placeholder: (the primitive it stands for, the angles of x it is differentiated by, in order)}.  E is linear
    in the accelerations (T is quadratic in the rates); ``kernel_program`` reduces it to the freedoms.

    With ``steering`` the tie rod is compliant (``tie_rod``, its energy in V).  The tyre's generalised force is
    -N ∂z_E/∂x with N = max(0, k_Tv Δ_v + c_Tv Δ̇_v): in contact the gradient of V_T and D_T (``lagrangian``'s T_x),
    off the road (or where it would pull) nothing."""
    e_x, _, e_phi = lagrangian()
    d_v, d_v_dot = tyre_deflection()
    e_z = wheel_kinematics()["E"][2]
    n = contact(K_T * d_v + C_T * d_v_dot)
    e_x = e_x - n * sympy.Matrix([partial(e_z, v) for v in X])
    if steering:
        _, v_i = tie_rod()
        e_x = e_x + sympy.Matrix([partial(v_i, v) for v in X])
    e = sympy.Matrix([*e_x, e_phi])
    acc = sympy.Matrix([*XDD, PHI_DD])
    a = sympy.Matrix([[dag.diff(ei, v) for v in acc] for ei in e])
    b = e.xreplace({v: 0 for v in acc})
    return a, b, stands_for([*a, *b])


def _closure_placeholders(steering=False):
    """Symbols for the closure's Jacobian J (3 × 3) and its residual's second derivatives ∂²r_i/∂x_j∂x_k (3 × 3 × 3,
    symmetric in j, k), and {symbol: (its residual row i, the angles it differentiates by)}.  With ``steering`` the
    tie rod's row is the coordinate α_K itself: (0, 0, 1), no second derivatives."""
    rows = 2 if steering else 3
    js = sympy.Matrix(3, 3, lambda i, j: sympy.Symbol(f"J{i}{j}", real=True) if i < rows else sympy.S(int(j == 2)))
    hs = {(i, j, k): sympy.Symbol(f"H{i}{min(j, k)}{max(j, k)}", real=True) if i < rows else sympy.S.Zero
          for i in range(3) for j in range(3) for k in range(3)}
    stands = {js[i, j]: (i, (X[j],)) for i in range(rows) for j in range(3)}
    stands.update({s: (i, (X[j], X[k])) for (i, j, k), s in hs.items() if i < rows and j <= k})
    return js, hs, stands


# --- the kernels: M and f, and their Jacobian, as straight-line programs ------------------------------------------

RATES = {False: ("z_k_dot", "phi_W_dot"), True: ("z_k_dot", "alpha_K_dot", "phi_W_dot")}
ACCELERATIONS = {False: ("z_k_dd", "phi_W_dd"), True: ("z_k_dd", "alpha_K_dd", "phi_W_dd")}
COORDINATES = {False: ("z_k",), True: ("z_k", "alpha_K")}  # the linkage's; the spin angle is cyclic
PARAMETERS = {False: ("W_W", "g", "J_W", "J_W_p", "k_S", "c_S", "l_s0", "k_Tv", "c_Tv"),
              True: ("W_W", "g", "J_W", "J_W_p", "k_S", "c_S", "l_s0", "k_Tv", "c_Tv", "k_I")}


@functools.lru_cache(maxsize=None)
def kernel_lets(steering=False, jacobian=False):
    """(lets, outputs) of ``kernel_program``: the assignments the outputs need, in order (derive.cache keeps them
    by input hash: building them takes SymPy several seconds)."""
    from derive.cache import cached, sources
    from derive.symbols import BY_NAME

    def build():
        prog, mf, jac = kernel_program(steering)
        out = jac if jacobian else mf
        return tuple(prog.needed(list(out))), out

    # what they are made of: the closure's expressions (the geometry, the frames, the sides), this module's and the
    # program's code, and the symbols (names and assumptions) of the table
    base, res = closure_values()
    inputs = [sympy.srepr([*base.values(), *res]), sympy.srepr([sym(n) for n in sorted(BY_NAME)]),
              *sources("model/eom.py", "program.py", "dag.py")]
    return cached(f"eom-{'steered' if steering else 'held'}{'-jacobian' if jacobian else ''}", build, inputs)


def _closure_rates(js, steering):
    """(G, solve): the closure's ẋ = G q̇ (G = ∂x/∂q, 3 × n_q) and ``solve(v)`` = J⁻¹ v, by Cramer's rule on J
    (held: 3 × 3) or, with the steering free (J's last row (0, 0, 1), α_K a coordinate), on its leading 2 × 2."""
    if not steering:
        adj, det = js.adjugate(), js.det(method="berkowitz")
        return adj[:, 0] / det, lambda v: adj * v / det
    j2 = js[:2, :2]
    adj, det = j2.adjugate(), j2.det()

    def solve(v):
        top = adj * (v[:2, 0] - js[:2, 2] * v[2]) / det
        return sympy.Matrix([top[0], top[1], v[2]])

    return sympy.Matrix.hstack(solve(sympy.Matrix([1, 0, 0])), solve(sympy.Matrix([0, 0, 1]))), solve


@functools.lru_cache(maxsize=None)
def kernel_program(steering=False):
    """(program, [M | f], Jacobian): the equations of motion at a solved state of the closure x as a straight-line
    program (derive.program): the primitives and the residual from the closure's expressions, their derivatives in x
    by forward differentiation (the symbols of ``equations_of_motion`` and J, H), the closure's rates, then
    Lagrange's equations E = a (ẍ, φ̈_W) + b reduced to the freedoms q (J ẋ = B q̇, ẋ = G q̇, ẍ = G q̈ + h,
    h = -J⁻¹ H[ẋ, ẋ]; the projection on G):

        M = [[Gᵀ a_xx G, Gᵀ a_xφ], [a_φx G, a_φφ]],   f = -[Gᵀ (a_xx h + b_x), a_φx h + b_φ]

    * [M | f]: n × (n+1), n = 2 (z_k, φ_W) or 3 (z_k, α_K, φ_W);
    * the Jacobian: ∂e/∂(q, q̇, z_road, ż_road) of the residual e = M q̈ - f at given accelerations q̈
      (n × (2 (n - 1) + 1 + 2)): the columns z_k (, α_K), ż_k (, α̇_K), φ̇_W, z_road, ż_road.  A coordinate's
      column is the chain rule through the closure, ∂e/∂q = (∂e/∂x) G; it is exact (the derivatives of the
      closure's expressions to third order, no differences).  Linearised, M δq̈ = -(∂e/∂q δq + ∂e/∂q̇ δq̇ +
      ∂e/∂z_road δz_road + ...), with M at the state."""
    from derive.program import Program

    a, b, stands = equations_of_motion(steering)
    js, hs, closure_stands = _closure_placeholders(steering)
    prog = Program("w")
    base, res = closure_values()
    vals = prog.add([*base.values(), *res])
    value, rows = dict(zip(base, vals)), vals[len(base):]
    for x in X:
        prog.direction(x, {x: 1})

    def of(what, variables):
        v = rows[what] if isinstance(what, int) else value[what]
        for x in variables:
            v = prog.d(v, x)
        return v

    sub = {ph: of(*what) for ph, what in sorted({**stands, **closure_stands}.items(), key=lambda kv: kv[0].name)}
    g_sym, solve = _closure_rates(js.xreplace(sub), steering)
    nq = len(COORDINATES[steering])
    g_ = sympy.Matrix(3, nq, prog.add(list(g_sym)))
    qd = sympy.Matrix([sym(r) for r in RATES[steering][:nq]])
    xd = prog.add(list(g_ * qd))
    hxx = sympy.Matrix([sum(hs[i, j, k].xreplace(sub) * xd[j] * xd[k] for j in range(3) for k in range(3))
                        for i in range(3)])
    h = sympy.Matrix(prog.add(list(-solve(sympy.Matrix(prog.add(list(hxx)))))))
    rate = dict(zip(XD, xd))
    a = sympy.Matrix(4, 4, prog.add(list(a.xreplace(sub).xreplace(rate))))
    b = sympy.Matrix(prog.add(list(b.xreplace(sub).xreplace(rate))))
    a_xx, a_xp, a_px, a_pp = a[:3, :3], a[:3, 3], a[3, :3], a[3, 3]
    m = sympy.BlockMatrix([[g_.T * a_xx * g_, g_.T * a_xp], [a_px * g_, sympy.Matrix([[a_pp]])]]).as_explicit()
    f = -sympy.Matrix.vstack(g_.T * (a_xx * h + b[:3, 0]), a_px * h + sympy.Matrix([b[3]]))
    n = m.rows
    out = prog.add([*m, *f])
    mf = sympy.Matrix(n, n, out[:n * n]).row_join(sympy.Matrix(out[n * n:]))
    acc = sympy.Matrix([sym(v) for v in ACCELERATIONS[steering]])
    e = prog.add(list(mf[:, :n] * acc - mf[:, n]))
    others = [sym(r) for r in RATES[steering]] + [Z_ROAD, Z_ROAD_D]
    for v in others:
        prog.direction(v, {v: 1})
    dx = sympy.Matrix([[prog.d(ei, x) for x in X] for ei in e])
    dq = prog.add(list(dx * g_))
    cols = [[dq[i * nq + j] for j in range(nq)] + [prog.d(ei, v) for v in others] for i, ei in enumerate(e)]
    return prog, mf, sympy.Matrix(cols)
