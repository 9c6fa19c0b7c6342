"""Cross-checks of §4.2, the gyroscopic moments (41)-(48).

The independent one: the gyroscopic moment is -dH/dt of the wheel whose spin axis is carried round,
computed in the vehicle's right-handed axes (x forward, y to the LEFT, z up: the right side's own
coordinates mirrored by diag(1, u, 1)) by differentiating H along the motion, with no cross product
and no -u; the paper's moment (its magnitude along its direction, in the side's own axes) must be it.
"""
from __future__ import annotations

import sympy

from derive.checks import COSINES, cross_check, free, mirror, vector
from derive.compare import Domain, compare, compare_numeric
from derive.model import frames, geometry, gyro
from derive.model.sides import u
from derive.symbols import sym

_GAMMA = {sym("Gamma"): gyro.roll_gamma()}


def _reconstructed(number):
    """The reconstructed forms of lost equation ``number`` (derive.paper.Lost), parsed."""
    from derive.symbols import canonical_names
    from derive.paper import all_lost
    from derive.paper.latex import parse

    record = next(r for r in all_lost() if r.number == number)
    return {k: parse(v, canonical_names()) for k, v in record.form_latex().items()}
_TO_VEHICLE = sympy.diag(1, u, 1)  # own xyz -> the vehicle's right-handed axes (y to the left)


def _vector(forms):
    """(λ, μ, ν) of a direction's forms; (47) prints λ = 0, which is no form (nothing to sample)."""
    return vector({"lambda": 0, **forms}, COSINES)


_DIRECTIONS = {43: gyro.steer_gyro_direction, 48: gyro.roll_gyro_direction}


@cross_check(43, 48)
def printed_mu_is_zero_where_y_r_is_the_spindle(d, derived, printed):
    """The printed μ = 0 of (43), (48): the direction's y_r component where α, σ are those α_K gives."""
    mu = _DIRECTIONS[d.number]()[1].xreplace(gyro.consistent_wheel_trig())
    return compare_numeric(f"({d.number}) printed μ = 0 where α, σ are those α_K gives (y_r the spindle)", mu, 0,
                           free(mu), d.domains, seed=d.number)


def _angular_momentum_rate(spindle_of, t, rate, J_W=gyro.J_W, J_W_p=gyro.J_W_p, omega=gyro.omega):
    """dH/dt at t = 0 of a wheel spinning at ω (rolling forward: about the vehicle's left) whose spindle
    (vehicle axes) is ``spindle_of(t)``, the whole wheel turning at ``rate`` (vehicle axes, physical)."""
    s = spindle_of(t)
    w = rate + u * omega * s  # the spindle points outward: to the left on the left wheel, the right on the right
    along = (w.T * s)[0]
    h = J_W * along * s + J_W_p * (w - along * s)
    return h.diff(t).subs(t, 0)


def _steered_wheel_moment():
    """-dH/dt of the wheel steered at α̇_K about the kingpin, in right-handed vehicle axes (H differentiated
    along the steering, no cross product)."""
    t = sympy.Symbol("t", real=True)
    k = _TO_VEHICLE * frames.kingpin_axis()

    def spindle(t):
        return _TO_VEHICLE * gyro.spindle_body(alpha_K=gyro.alpha_K + gyro.alpha_K_dot * t)

    return -_angular_momentum_rate(spindle, t, gyro.alpha_K_dot * k)


@cross_check(42)
def steer_moment_is_minus_the_rate_of_change_of_the_wheels_angular_momentum(d, derived, printed):
    """(42) = -dH/dt on η, the wheel steered at α̇_K about the kingpin, at any λ, θ_K, α_K."""
    m = _steered_wheel_moment()
    eta = _TO_VEHICLE * frames.kingpin_frame().T * gyro.steer_direction_kingpin()
    got = (m.T * eta)[0]
    return compare_numeric("(42) = -dH/dt of the steered wheel on η, right-handed vehicle axes", d.forms["value"], got,
                   free(got), {**d.domains, **derived[43].domains}, seed=42)


@cross_check(43)
def steer_moment_vector_is_42_along_43(d, derived, printed):
    """(42)'s magnitude along (43)'s direction (wheel frame, at the α, σ that α_K gives) = -dH/dt."""
    m = _steered_wheel_moment()
    angles = gyro.consistent_wheel_trig()
    direction = gyro.steer_gyro_direction().xreplace(angles)
    paper = derived[42].forms["value"] * _TO_VEHICLE * frames.wheel_frame().T.xreplace(angles) * direction
    return compare_numeric("(42) along (43) = -dH/dt of the steered wheel, right-handed vehicle axes", paper, m, free(m),
                   {**d.domains, **derived[42].domains}, seed=43)


@cross_check(42)
def steer_moment_tends_to_J_W_omega_alpha_K_dot_sin_eps(d, derived, printed):
    """The text after (42): for α̇_K ≪ ω, M_α → J_W ω α̇_K sin ε (the ratio's limit, symbolically)."""
    x = sympy.Symbol("x", positive=True)
    m = d.forms["value"].xreplace({gyro.alpha_K_dot: x * gyro.omega})
    ratio = sympy.limit(sympy.cancel(m / (gyro.J_W * gyro.omega**2 * x * sympy.sin(gyro.eps))), x, 0)
    return compare("(42) as α̇_K / ω → 0: M_α / (J_W ω α̇_K sin ε) → 1", ratio, 1, free(ratio), d.domains, seed=42)


@cross_check(42)
def steer_components_put_in_41_give_42(d, derived, printed):
    comps = {sym(k): v for k, v in d.forms.items() if k != "value"}
    m = derived[41].forms["value"].xreplace(comps)
    return compare("(42) with (41): the η component from the ξ, ζ components is (42)", m, d.forms["value"], free(m),
                   d.domains, seed=42)


@cross_check(42, 45, 46)
def components_are_odd(d, derived, printed):
    return [e for k, f in d.forms.items() if k not in ("value", "Gamma")
            for e in compare(f"({d.number}) mirror rule: {k} is odd", mirror(f), -f, free(f), d.domains, seed=d.number)]


@cross_check(43, 47, 48)
def gyro_direction_is_a_unit_vector(d, derived, printed):
    v = gyro.roll_gyro_direction_body() if d.number == 47 else _DIRECTIONS[d.number]()
    return compare(f"({d.number}) the direction is a unit vector (any α, σ)", (v.T * v)[0], 1, free(v), d.domains,
                   seed=d.number)


@cross_check(43, 47, 48)
def gyro_direction_is_even(d, derived, printed):
    v = gyro.roll_gyro_direction_body() if d.number == 47 else _DIRECTIONS[d.number]()
    return compare(f"({d.number}) mirror rule: the own-frame direction cosines are even", mirror(v), v, free(v),
                   d.domains, seed=d.number)


@cross_check(43)
def steer_direction_is_forward_in_the_wheel_plane(d, derived, printed):
    """η at α = σ = λ = θ_K = α_K = 0 is x_r, forward; and it is normal to the spindle and the kingpin."""
    eta = frames.kingpin_frame().T * gyro.steer_direction_kingpin()
    s, k = gyro.spindle_body(), frames.kingpin_axis()
    straight = gyro.steer_gyro_direction().xreplace(
        {gyro.alpha: 0, gyro.sigma: 0, gyro.lam: 0, gyro.theta_K: 0, gyro.alpha_K: 0})
    return (compare("(43) straight ahead, M_α's direction is x_r (forward)", straight, sympy.Matrix([1, 0, 0]),
                    set(), seed=43)
            + compare("(43) η is normal to the spindle and to the kingpin", sympy.Matrix([(eta.T * s)[0], (eta.T * k)[0]]),
                      sympy.zeros(2, 1), free(eta.T * s), d.domains, seed=43))


# (45), (46): the same reconstruction under both numbers (derive/paper/gyro.py), so the same checks

@cross_check(45, 46)
def printed_44_with_the_reconstructed_components_is_the_roll_moment(d, derived, printed):
    """The surviving magnitude line of (44), with the reconstructed components, gives -u (ψ̇ × H_ψ) on η'."""
    comps = {sym(k): v.xreplace(_GAMMA) for k, v in _reconstructed(d.number).items() if k not in ("value", "Gamma")}
    m = printed[44]["value"].xreplace(comps)
    return compare(f"({d.number}) printed magnitude line of (44) with the reconstructed components = -u (ψ̇ × H_ψ) "
                   "on η'", m, gyro.roll_gyro_moment(), free(m), d.domains, seed=d.number)


@cross_check(45, 46)
def reconstructed_magnitude_along_printed_47_is_minus_dH_dt(d, derived, printed):
    """The reconstructed magnitude along the printed direction (47) = -dH/dt of the wheel on the rolling body."""
    t = sympy.Symbol("t", real=True)
    s0 = _TO_VEHICLE * gyro.spindle_body()
    turn = frames.frame_rotation("x", gyro.psi_dot * t).T  # the body turns at ψ̇ about x (right-hand)

    def spindle(t):
        return turn * s0

    m = -_angular_momentum_rate(spindle, t, gyro.psi_dot * sympy.Matrix([1, 0, 0]))
    direction = _vector(printed[47]).xreplace(_GAMMA)
    paper = _reconstructed(d.number)["value"].xreplace(_GAMMA) * _TO_VEHICLE * direction
    return compare_numeric(f"({d.number}) printed (47) direction with the reconstructed magnitude: M_ψ (λ, μ, ν) = "
                           "-dH/dt of the wheel on the rolling body, right-handed vehicle axes", paper, m, free(m),
                           d.domains, seed=d.number)  # λ, which the magnitude lacks, at any angle: (47) is a rotation's row


@cross_check(45, 46)
def reconstructed_magnitude_is_printed_44_with_the_reconstructed_components(d, derived, printed):
    comps = {sym(k): v.xreplace(_GAMMA) for k, v in _reconstructed(d.number).items() if k not in ("value", "Gamma")}
    m = printed[44]["value"].xreplace(comps)
    return compare(f"({d.number}) printed magnitude line of (44) with the reconstructed components = the "
                   "reconstructed magnitude", m, _reconstructed(d.number)["value"].xreplace(_GAMMA), free(m), d.domains,
                   seed=d.number)



@cross_check(44)
def the_prose_of_line_632_names_the_spindle_zeta_prime(d, derived, printed):
    """Line 632 prints ξ' four times: 'ξ' はホイール・スピンドル方向、ξ' は x 軸と ξ' 軸を含む平面内において ξ' 軸に垂直に
    車体前方にとった軸、η' はこれらに垂直下方にとった軸'.  Read with ζ' the spindle (the first, third and fourth ξ'
    are ζ'), the forward axis ξ' and the magnitude line's triad η' = ζ' × ξ' give the downward η' that (47) prints.
    The other reading that changes one glyph (the second ξ' read ζ': ξ' the spindle, ζ' forward) gives
    η' = ζ' × ξ' = -(47), upward, against '垂直下方' (downward): it fails."""
    s = gyro.spindle_body()
    x = sympy.Matrix([1, 0, 0])
    forward = (x - s[0] * s) / sympy.sqrt(1 - s[0] ** 2)  # in the plane of x and the spindle, normal to it, forward
    down = _vector(printed[47]).xreplace(_GAMMA)
    read, other = s.cross(forward), forward.cross(s)  # η' = ζ' × ξ' with ζ' = spindle, and with ξ' = spindle
    upright = {gyro.lam: 0, gyro.theta_K: 0, gyro.alpha_K: 0}
    return (compare("(44) line 632 read with ζ' the spindle: η' = ζ' × ξ' is the printed (47) direction", read, down,
                    free(read), d.domains, seed=44)
            + compare("(44) line 632 read with ξ' the spindle (the second ξ' read ζ'): η' = ζ' × ξ' is minus the "
                      "printed (47) direction, upward against 垂直下方: that reading fails", other, -down, free(other),
                      d.domains, seed=44)
            + compare("(44) the other reading with the kingpin upright and α_K = 0: η' points up, ν = +sin ε",
                      other.xreplace(upright)[2], sympy.sin(geometry.eps), {geometry.eps}, d.domains, seed=44))

@cross_check(47)
def roll_direction_is_normal_to_the_plane_of_J_K_and_U(d, derived, printed):
    """(47) is normal to the spindle J→K and to KU, U = (0, y_k, z_k) (so KU is along -x), and downward;
    the printed λ = 0 is its x component."""
    v = gyro.roll_gyro_direction_body()
    s = gyro.spindle_body()
    ku = sympy.Matrix([0, sym("y_k"), sym("z_k")]) - sympy.Matrix([sym("x_k"), sym("y_k"), sym("z_k")])
    straight = v.xreplace({gyro.lam: 0, gyro.theta_K: 0, gyro.alpha_K: 0})
    return (compare("(47) normal to the spindle and to KU", sympy.Matrix([(v.T * s)[0], (v.T * ku)[0]]),
                    sympy.zeros(2, 1), free(v) | {sym("x_k")}, {**d.domains, sym("x_k"): Domain(0.02, 0.1)}, seed=47)
            + compare("(47) printed λ = 0: the normal's x component", v[0], 0, free(v[0]), d.domains, seed=47)
            + compare("(47) with the kingpin upright and α_K = 0, η' points down: ν = -sin ε", straight[2],
                      -sympy.sin(geometry.eps), {geometry.eps}, d.domains, seed=47))


@cross_check(48)
def printed_48_is_4_applied_to_printed_47(d, derived, printed):
    """(48)'s λ and ν are (4)'s first and third rows applied to (47) (the μ of (48) needs y_r = spindle)."""
    m = frames.wheel_frame() * _vector(printed[47])
    got = sympy.Matrix([m[0], m[2]]).xreplace({sym("Gamma"): printed[48]["Gamma"]})
    want = sympy.Matrix([printed[48]["lambda"], printed[48]["nu"]]).xreplace({sym("Gamma"): printed[48]["Gamma"]})
    return compare("(48) printed λ, ν = (4) applied to printed (47)", want, got, free(got), d.domains, seed=48)
