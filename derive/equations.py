"""What the model derives for each equation number, and which kernels implement it.

The audit compares each printed form (``derive/paper``) with the derived
form of the same name here.  A ``relation`` form is checked by substituting
the derived solution into the printed relation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from derive.compare import Domain
from derive.model import arms, frames, geometry, gyro, kingpin, laws, motion, point, wheel
from derive import symbols
from derive.symbols import BY_NAME, sym
from derive.terms import TermTable


# what an Approximation's ``angle`` expression is written in: the form's value
APPROXIMATION_VALUE = sympy.Symbol("value", real=True)


@dataclass(frozen=True)
class Approximation:
    """A printed form that is the derived one with a term dropped: ``expr`` the derived form without it, ``dropped``
    what is dropped (in words), ``stated`` whether the paper says it drops it, ``text`` what the paper's text says
    about it (quoted, with its line).  The audit measures the size of what is dropped; an approximation the paper
    does not state gives the verdict ``unstated-approximation``."""

    expr: object
    dropped: str
    stated: bool
    text: str
    # the remarks of the text near it that a reader may take for a statement of it, and why they are not (quoted,
    # with their lines), or ""
    remarks: str = ""
    # where the exact form is the project's reading of the text's definition, not the text itself: what the text
    # says (quoted, with its line) and how the project reads it, or ""
    reading: str = ""
    # (symbol, expression of ``value``) where the form is a function of an angle (tan ψ): the worked example gives
    # the angle, exact and printed, in degrees; ``value`` stands for the form's value
    angle: tuple | None = None
    # why the relative size at the worked example is what it is, where it is large, or ""
    relative_note: str = ""


@dataclass(frozen=True)
class Derivation:
    number: int
    name: str  # physical name, as in the API: its model function's
    how: str  # one sentence: what it is derived from
    forms: dict  # form name -> SymPy Matrix/Expr, or for "relation" a {symbol: solution} dict
    # Where this derivation is compared wider or narrower than the symbol table's physical domains
    # (derive.symbols.DOMAINS), and why: {symbol: Domain}.  ``domains`` is the whole sampling box.
    sample: dict = field(default_factory=dict)
    definition: bool = False  # a law or definition: nothing to derive (verdict "definition")
    quantity: str = ""  # symbol-table name of the scalar its "value" form computes (for the mirror rule)
    # form -> Approximation: where the printed form is the derived one with a term dropped
    approximations: dict = field(default_factory=dict)
    # symbol -> (its value, where the text defines it): substituted into the printed forms before they
    # are compared (l_I of (18) is "the length of the tie rod", |HI|)
    given: dict = field(default_factory=dict)
    # a balance's terms, for the report's table of each force's point, arm and direction (derive.terms.TermTable)
    terms: object = None

    def __post_init__(self):
        if self.definition and self.approximations:
            raise ValueError(f"({self.number}): a definition has nothing derived to approximate: a printed form that "
                             "is the derived one with a term dropped is no definition")

    @property
    def kernels(self) -> tuple[str, ...]:
        """The kernels that implement this equation: every kernel and solver spec that cites it (derive/kernels.py)."""
        from derive.kernels import implementing

        return implementing(self.number)

    @property
    def domains(self) -> dict:
        """{symbol: Domain} for every variable of the forms that the symbol table gives a domain,
        with this derivation's stated ``sample`` over it."""
        free = set()
        for f in self.forms.values():
            # a relation's solved symbols are substituted, not sampled
            free |= set().union(*(v.free_symbols for v in f.values())) if isinstance(f, dict) else f.free_symbols
        for a in self.approximations.values():
            free |= a.expr.free_symbols
        out = {s: Domain(*BY_NAME[s.name].domain) for s in free if BY_NAME[s.name].domain}
        out.update(self.sample)
        missing = sorted(s.name for s in free - set(out) - {sym("u")} if s not in self.given)
        if missing:
            raise ValueError(f"({self.number}): no physical domain for {missing}: add it to derive.symbols.DOMAINS "
                             "(or state where this derivation samples it)")
        return dict(sorted(out.items(), key=lambda kv: kv[0].name))


def derivation(number, model, how, forms=None, **kw):
    """The derivation of equation ``number`` by model function ``model``: its name is the function's,
    its form by default the function's value (whose symbol is then the equation's quantity)."""
    if forms is None:
        forms = {"value": model()}
        if len(model.outputs) == 1 and model.outputs[0] in BY_NAME:
            kw.setdefault("quantity", model.outputs[0])
    return Derivation(number, model.__name__, how, forms, **kw)


def _frame(number, model, how, forms=("factors", "expanded")):
    """A frame: compared at any angle (a rotation matrix holds for all of them)."""
    m = model()
    return derivation(number, model, how, {f: m for f in forms},
                  sample={s: ANY_ANGLE for s in m.free_symbols if BY_NAME[s.name].unit == "rad"})


def _components(vector):
    return dict(zip(("lambda", "mu", "nu"), vector))


def derivations() -> dict[int, Derivation]:
    """Every derivation by number.  Built once per process (about a second and a half of SymPy); each call
    returns its own dict of the same (frozen) derivations."""
    if not _DERIVED:
        _DERIVED.update((d.number, d) for d in _build())
    return dict(_DERIVED)


_DERIVED: dict[int, Derivation] = {}


def _build() -> list[Derivation]:
    items = [
        _frame(1, frames.road_frame, "pitch φ about y, then roll ψ about x_R, senses as §2 states them"),
        _frame(2, frames.lower_arm_frame, "θ_L about z, φ_L about y'_L, θ_oa about x_L, senses as §2 states them"),
        _frame(3, frames.upper_arm_frame, "the rotations of (2) for the upper arm: θ_U, φ_U, θ_bc", ("expanded",)),
        _frame(4, frames.wheel_frame, "steer α about z (same sense both wheels), camber σ about x_r"),
        derivation(5, frames.kingpin_theta_K,
               "caster γ is the side-view inclination of the kingpin axis (third row of (6)); solved for θ_K",
               {"relation": {frames.theta_K: frames.kingpin_theta_K()}},
               # the two-argument form holds for |γ|, |λ| < 90°: compared far past the physical range
               sample={frames.gamma: Domain(-1.2, 1.2), frames.lam: Domain(-1.2, 1.2)}),
        _frame(6, frames.kingpin_frame, "λ about x, then θ_K about y_K, senses as §2 states them"),
        _frame(7, frames.wheel_from_road, "the product (4)(1)^{-1} with the inverse of (1) its transpose", ("expanded",)),
        derivation(8, geometry.ground_steer_angle,
               "the heading of the line where the wheel plane meets the road plane, from the spindle row of (7)",
               sample=_ROAD_DOMAIN),
        derivation(9, geometry.ground_camber, "the inclination of the spindle (second row of (7)) to the road plane",
               sample=_ROAD_DOMAIN),
        derivation(10, geometry.spindle_direction_kingpin,
               "the spindle at ε from the kingpin's downward direction, turned about the kingpin by α_K",
               _components(geometry.spindle_direction_kingpin()), definition=True,
               # a unit vector turned about z_K: it holds at any angle (ε's physical range, to 1.55, included)
               sample={geometry.eps: ANY_ANGLE, geometry.alpha_K: ANY_ANGLE}),
        derivation(11, geometry.kingpin_rotation_angle,
               "the wheel plane normal to the spindle (10) in body axes through (6), its horizontal trace at u tan α",
               {"value": geometry.kingpin_rotation_angle(), **geometry.kingpin_rotation_helpers()},
               quantity="alpha_K", sample={frames.alpha: Domain(*symbols.FULL_LOCK)}),
        derivation(12, geometry.contact_travel_angle,
               "the rigid-body velocity of the contact centre under body yaw plus the centre of gravity's velocity, in road axes",
               approximations={"value": Approximation(
                   geometry.contact_travel_angle(exact=False),
                   "the yaw term -u θ̇ (c + y'_e) sin ψ sin φ of the lateral velocity (second order in roll and pitch)",
                   stated=False, text="the text before (12) (line 243) gives the velocity components of the yaw, "
                   "(a + x'_e) θ̇ cos ψ and u (c + y'_e) θ̇ cos φ, as they are: it does not say that a term is left out",
                   remarks=REMARKS)}),
        derivation(13, geometry.wheel_spin_rate, "rolling without slip along the wheel's heading",
               {"relation": {geometry.omega: geometry.wheel_spin_rate()}}),
        derivation(14, geometry.contact_speed, "the contact centre's speed from its longitudinal velocity and θ_W"),
        derivation(15, geometry.front_slip_angle, "heading on the road minus direction of travel of the contact centre",
               definition=True),
        derivation(16, geometry.lower_arm_angle, "the tip A in the frame of (2) before its last rotation: sin θ_oa = -z'/l_L"),
        derivation(17, geometry.upper_arm_angle, "the tip B, from the pivot C, in the frame of (3) before its last rotation"),
        derivation(18, geometry.tie_rod_direction, "the unit vector from H to I in the orthonormal xyz frame",
               _components(geometry.tie_rod_direction()), definition=True,
               given={sym("l_I"): (geometry.distance(point("h"), point("i")),
                                   "the text after (18): l_I is the length of the tie rod HI")}),
        derivation(19, geometry.spring_direction, "the unit vector from P to Q in the orthonormal xyz frame",
               _components(geometry.spring_direction()), definition=True,
               given={geometry.l_s: (geometry.spring_length(), "the text after (19) and (20): l_S is the length of PQ")}),
        derivation(20, geometry.spring_length, "the Euclidean distance of P and Q in the orthonormal xyz frame",
               definition=True),
        derivation(21, geometry.spring_deflection, "free length minus length: compression positive", definition=True),
        derivation(22, geometry.spring_seat, "the point of the segment OA (O the origin) at the distance l_P from O",
               {f"relation_{c}": dict(zip(point("p"), geometry.spring_seat(l_L=_OA))) for c in "xyz"},
               given={sym("l_L"): (_OA, "the text after (16): l_L is the length of the lower arm OA, "
                                        "O the origin of xyz")}),
        # §4.1 the road forces, the tyre and the points of action, (23)-(36) (derive/model/wheel.py)
        # (23)-(26): one row of road_forces_wheel_frame each, by its three components.  The forces, points and
        # directions of (23)-(36) are made of rotations alone, so their angles are compared past ±90° (a misread
        # angle shows at its full size there).
        *[derivation(n, wheel.road_forces_wheel_frame, how, dict(zip("xyz", wheel.road_forces_wheel_frame()[k, :])),
                     sample=dict.fromkeys(wheel.ROTATION_ANGLES, ANY_ANGLE))
          for k, (n, how) in enumerate((
              (23, "N along the road normal z_R, (0, 0, N) in road axes, carried into the wheel frame by (7)"),
              (24, "C to the vehicle's left of the travel θ_W in the road plane, carried by (7)"),
              (25, "R against the travel θ_W in the road plane, carried by (7)"),
              (26, "S_C to the vehicle's left of the ground heading α_R in the road plane, carried by (7)")))],
        *[derivation(n, wheel.tyre_deflection, how, {"value": wheel.tyre_deflection()[k]}, quantity=q,
                     sample=dict.fromkeys(wheel.ROTATION_ANGLES, ANY_ANGLE))
          for k, (n, q, how) in enumerate((
              (27, "Delta_u", "the y_r components of N, C, R, S_C (7) summed, over the lateral stiffness"),
              (28, "Delta_v", "the z_r components of N, C, R, S_C (7) summed, over the vertical stiffness")))],
        derivation(29, wheel.effective_radius, "the unloaded radius less the vertical deformation", definition=True),
        derivation(30, wheel.deflected_contact_centre, "E moved by Δ_u along y_r and Δ_v along z_r, the rows of (4)",
                   dict(zip("xyz", wheel.deflected_contact_centre())),
                   sample=dict.fromkeys(wheel.ROTATION_ANGLES[:2], ANY_ANGLE)),
        *[derivation(n, wheel.force_application_points, how, dict(zip("xyz", wheel.force_application_points()[k, :])),
                     sample=dict.fromkeys(wheel.ROTATION_ANGLES, ANY_ANGLE))
          for k, (n, how) in enumerate((
              (31, "E' plus d'' along the travel t_W (θ_W in the road plane, carried by (7))"),
              (32, "E' minus d''' along the travel t_W"),
              (33, "E' minus d* along the ground heading t_R (α_R in the road plane, carried by (7))")))],
        # (34)-(36): each printed relation holds on the derived spindle force
        *[derivation(n, wheel.spindle_force, "(W_W/g)(a* + V_F²/ρ n_W) = N + C + R + S_C + the spindle's force, in "
                     f"wheel axes, n_W to the vehicle's left of θ_W, ρ > 0 for a left turn: the {c} component",
                     {"relation": {sym(s): wheel.spindle_force()[k]}},
                     # the relation's unknown is substituted; its domain is where the cross-check of the right-hand
                     # side (derive/checks/wheel.py) samples it
                     sample={**dict.fromkeys(wheel.ROTATION_ANGLES, ANY_ANGLE), sym(s): Domain(*BY_NAME[s].domain)})
          for k, (n, c, s) in enumerate(((34, "x_r", "X_r"), (35, "y_r", "Y_r"), (36, "z_r", "Z_r")))],

        # §4.1 the wheel's rotation, (37)-(40) (derive/model/motion.py)
        derivation(37, motion.spindle_moments,
               "about the x_r-parallel axis through K: J'_W φ̈*_x = the physical moments u (arm × F)_x of N at E'', "
               "C and R at E''', S_C at E* (arms from K = E' - Δ_u y_r + r_e z_r) + u M_Wx(r) + the gyro moments",
               motion.moment_terms("x"), terms=_moment_table("x")),
        derivation(38, motion.wheel_spin_acceleration,
               "about the spin axis y_r: J_W φ̈*_y = u (Σ arm × F)_y + the gyro moments; no spindle moment",
               motion.moment_terms("y"), terms=_moment_table("y")),
        derivation(39, motion.spindle_moments,
               "about the z_r-parallel axis through K: J'_W φ̈*_z = u (Σ arm × F)_z + u M_Wz(r) + the gyro moments",
               motion.moment_terms("z"), terms=_moment_table("z")),
        derivation(40, motion.wheel_rotation_angles,
               "the rotations about stationary axes ∥ x_r, y_r, z_r in the physical sense: the spindle's tilt out of "
               "the road plane, rolling without slip, and the heading about z_r from the stationary vertical plane",
               {"phi_star_x": motion.camber_rotation(), "phi_star_y_dot": motion.spin_rate(),
                "phi_star_z": motion.heading_rotation()},
               given={sym("sigma_R"): (geometry.ground_camber(), "(9): σ_R, the ground camber")},
               approximations={"phi_star_z": Approximation(
                   motion.heading_rotation(exact=False),
                   "the body's roll ψ and pitch φ (the print measures steer α and camber σ against the body, which is "
                   "the road only with no roll or pitch)",
                   stated=False, text="the text after (39) (line 576) defines φ*_z as the rotation about a stationary "
                   "axis parallel to z_r and prints it in α, θ, σ alone: it does not say that roll and pitch are left out",
                   remarks=REMARKS,
                   reading="the exact φ*_z is the project's reading of the text's definition, line 576: "
                   "'車輪重心を通りそれぞれ x, y, z 座標軸に平行な静止座標軸まわりの回転角' (the rotation angles about the "
                   "stationary axes through the wheel's centre of gravity parallel to the x, y, z axes), read as the "
                   "axes parallel to x_r, y_r, z_r (the subscripts (x) of φ*_{x(x)} ... are the OCR's (r), as in (37)-"
                   "(39)), and φ*_z as the heading of x_r about z_r from the stationary vertical plane (the road frame "
                   "turned back by the yaw θ).  It is the reading under which the printed form is exact at zero roll and "
                   "pitch; the sizes below hold against it, not against the text itself")},
               # the printed tan⁻¹ holds while the heading α + θ is within ±90°
               sample={sym("theta"): Domain(-0.8, 0.8)}),

        # §4.2 the gyroscopic moments, (41)-(48) (derive/model/gyro.py)
        # (41), (44): the vector law is the definition; the magnitude line printed after it is derived from the law
        # (the η component of the cross product in the text's triad) and checked, not a definition
        derivation(41, gyro.steer_gyro_magnitude,
               "the η component of -u (α̇_K × H_α) for two vectors of the ξζ plane, in the triad ξ, η = ζ × ξ, ζ"),
        derivation(42, gyro.steer_gyro_moment,
               "-u (α̇_K × H_α) on η, α̇_K along the kingpin, the spin u ω along the spindle at ε, H_α from J_W, J'_W",
               {"value": gyro.steer_gyro_moment(), **gyro.steer_components()}, quantity="M_a"),
        derivation(43, gyro.steer_gyro_direction,
               "η (the wheel plane's trace on the plane through K normal to the kingpin) through (6) and (4); "
               "μ where α, σ are those α_K gives",
               {"relation_plane": gyro.wheel_plane_points(), "relation_line": gyro.intersection_points(),
                "lambda": _STEER_DIRECTION[0], "nu": _STEER_DIRECTION[2]}),
        derivation(44, gyro.roll_gyro_magnitude,
               "the η' component of -u (ψ̇ × H_ψ) for two vectors of the ξ'ζ' plane, in the triad ξ', η' = ζ' × ξ', ζ'"),
        # (45), (46): lost, and which was which the text does not tell; both are compared with what the gap must
        # hold (derive/paper/gyro.py), the components and the magnitude
        *[derivation(n, gyro.roll_gyro_moment, "the lost text between (44) and (47), as the project reconstructs it: "
                     "the roll rate ψ̇ along x and H_ψ (J_W, J'_W, the spin u ω along the spindle of (10), (6)) "
                     "projected on ξ', ζ', and -u (ψ̇ × H_ψ) projected on η'",
                     {**gyro.roll_components(), "value": gyro.roll_gyro_moment()}, quantity="M_psi",
                     given={sym("Gamma"): (gyro.roll_gamma(), "the line after (48): Γ, as (47), (48) use it (compared "
                                                             "there)")}) for n in (45, 46)],
        derivation(47, gyro.roll_gyro_direction_body, "η' = ζ' × x / |ζ' × x|, the downward normal of the plane "
               "of the spindle and x, with the spindle of (10) through (6)",
               {"mu": _ROLL_DIRECTION_BODY[1], "nu": _ROLL_DIRECTION_BODY[2], "Gamma": gyro.roll_gamma()}),
        derivation(48, gyro.roll_gyro_direction, "η' of (47) through (4); μ where α, σ are those α_K gives; "
               "Γ = |ζ' × x|^2", {"lambda": _ROLL_DIRECTION[0], "nu": _ROLL_DIRECTION[2],
                                  "Gamma": gyro.roll_gamma()}),

        # §4.3 the kingpin part, (49)-(54) (derive/model/kingpin.py)
        *[derivation(n, kingpin.upright_equilibrium, how, {"lhs": _KINGPIN[k]}, sample=_KINGPIN_SAMPLE,
                     terms=TermTable("coefficients", "x_K y_K z_K", "A", k % 3, k >= 3,
                                     kingpin.term_structure(wheel_on_spindle=n == 54)))
          for k, (n, how) in enumerate((
              (49, "the forces on the kingpin part along x_K: -(X_r, Y_r, Z_r) at K through m_K m_r^T, the lower arm's "
                   "(X_L, Y_L, Z_L) through m_K m_L^T, the upper arm's (X_U, Y_U, 0) through m_K m_U^T, F_I along +HI "
                   "through m_K"),
              (50, "the same forces along y_K"),
              (51, "the same forces along z_K"),
              (52, "the moments about the axis through A parallel to x_K, physical sense: u (r × F) in own kingpin "
                   "coordinates for each force (K = (0, 0, l_J) + l_K s, B = (0, 0, l_B), H = G + l_GH (-sin, cos, 0)"
                   "(u α_K + φ_kh)) and the reacted spindle moment -u m_K m_r^T (M_Wx(r), 0, M_Wz(r))"),
              (53, "the same moments about the axis through A parallel to y_K"),
              (54, "the same moments about the axis through A parallel to z_K, the wheel's axis y_r the spindle JK "
                   "(10) through (6) (the wheel turns on it): Y_r, along it through K and J, has no moment about the "
                   "kingpin")))],

        # §4.4 the arms, (55)-(62) (derive/model/arms.py)
        # each a balance "... = 0", compared as its left-hand side: the forces on the arm in arm components, the
        # moments in the own-coordinate sense (u times the physical moment: a common factor, left out as the print does);
        # the given forces, the arms' forces on the kingpin part (§4.3's rows, no physical domain in the table yet),
        # sampled as a front corner's, to 15 kN either way
        *[derivation(n, arms.lower_arm_equilibrium, how, {"lhs": arms.paper_lower_arm()[k]},
                     sample={sym(f): Domain(-15000.0, 15000.0) for f in ("X_L", "Y_L", "Z_L")})
          for k, (n, how) in enumerate((
              (55, "the lower arm's forces along x_L: -X_L at A from the kingpin part, the spring's -F_S (λ_S, μ_S, "
                   "ν_S) at P (compression positive, (66)) in lower-arm components through (2), and X'_L from the body"),
              (56, "the lower arm's forces along y_L, as (55)"),
              (57, "the lower arm's forces along z_L, as (55)"),
              (58, "the lower arm's moments about x_L through O, (r × F)_x with A = (0, l_L, 0), P = (0, l_P, 0) in "
                   "lower-arm components ((16), (22)); a revolute axis: no reaction moment about it"),
              (59, "the lower arm's moments about z_L through O, (r × F)_z, with the constraint moment M'_L")))],
        *[derivation(n, arms.upper_arm_equilibrium, how, {"lhs": arms.paper_upper_arm_in_arm_axes()[k]},
                     sample={sym(f): Domain(-15000.0, 15000.0) for f in ("X_U", "Y_U")})
          for k, (n, how) in enumerate((
              (60, "the upper arm's forces along x_U: -X_U at B from the kingpin part, X'_U from the body"),
              (61, "the upper arm's forces along y_U, as (60)"),
              (62, "the upper arm's moments about z_U through C, (r × F)_z with B - C = (0, l_U, 0) in upper-arm "
                   "components (17), and the constraint moment M_U; Z_U = 0 by its moment about x_U")))],

        # §4.5 the laws, (63)-(67) (derive/model/laws.py)
        derivation(63, laws.cornering_force, "a law: the cornering power times the slip angle, C and β_F left "
                   "positive on both wheels", definition=True),
        derivation(64, laws.road_resistance, "a law: μ_r0 (1 + m |β_F|^n) N, read with |β_F|^n (R even and ≥ 0 "
                   "for a slip either way; β_F^n is not real for β_F < 0 and a non-integer n)", definition=True,
                   # compared where the printed β_F^n and the reading |β_F|^n are one: β_F ≥ 0
                   sample={sym("beta_F"): Domain(0.0, 0.2)}),
        derivation(65, laws.camber_thrust, "a law: C_C σ_R towards the side the top leans to, σ_R top outward "
                   "positive and S_C left positive: the factor u", definition=True),
        derivation(66, laws.spring_force, "a law: spring and damper in parallel, δ (21) compression positive",
                   definition=True),
        derivation(67, laws.body_roll_angle,
                   "both contact centres E' on the one road plane, its normal the third row of (1) for each side, "
                   "the sides' origins 2c apart: n · (E'_l - E'_r) = 0 in vehicle axes, solved for tan ψ",
                   {"tan_psi": laws.roll_tangent()},
                   approximations={"tan_psi": Approximation(
                       laws.roll_tangent(exact=False),
                       "the pitch φ (the print takes φ = 0: its terms sin φ (x'_el - x'_er) and the factor cos φ of "
                       "z'_er - z'_el)",
                       stated=False, text="the text before (67) (line 805) states one condition, a plane road "
                       "(路面が平面の場合は): it does not say that the pitch is taken as zero",
                       remarks=REMARKS, angle=(sym("psi"), sympy.atan(APPROXIMATION_VALUE)),
                       relative_note="the roll is small there while the dropped sin φ (x'_el - x'_er) is of the first "
                       "order in the pitch and in the contacts' fore-aft offset (x'_el ≠ x'_er), so the relative size "
                       "grows without bound as ψ → 0; with the contacts abreast only the cos φ part is left, of the "
                       "second order in φ")}),
    ]
    return items


# The remarks of the text on small angles and simplification, which a reader may take for a statement of an
# approximation of (12), (40) or (67); none names them (no equation number of the three is cited anywhere else)
_REMARK_169_176 = ("line 176 (on Fig. 9 and (8)): 'ロール角、ピッチ角、キングピンの下端変位による影響はきわめて小さい。これは実際上の"
                   "ロール角、ピッチ角が微小であることから明らかである' (the effect of roll and pitch is very small, as "
                   "they are small in practice) measures their effect on (8), which is exact; it drops nothing")
_REMARK_204 = ("line 204 (on Fig. 10 and (9)): '計算の便宜上ピッチ角は0としてある' (pitch set to 0 for convenience) is said of "
               "that figure's computation only; where the authors set the pitch to 0, they say so")
_REMARK_847 = ("line 847 (§6): '実用上簡略化(あるいは線型化)して差し支えない関係も多いと思われる' (many relations may be simplified "
               "or linearised in practice) names no relation and leaves the simplification to a later report "
               "(後日あらためて報告する); the relations as printed are the unsimplified ones")
REMARKS = f"{_REMARK_169_176}; {_REMARK_204}; {_REMARK_847}"


def _moment_table(axis):
    """(37)-(39) term by term: each road force's point of action, arm from K and direction, wheel axes."""
    return TermTable("products", "x_r y_r z_r", "K", "xyz".index(axis), True, motion.moment_structure())


# §4.2: the gyroscopic moments' directions (all inputs free) and Γ of (48), which (45)-(47) use
_STEER_DIRECTION = gyro.steer_gyro_direction()
_ROLL_DIRECTION = gyro.roll_gyro_direction()
_ROLL_DIRECTION_BODY = gyro.roll_gyro_direction_body()

# §4.3: the kingpin part's six balances at the paper's points.  They are identities of the rotations, so the
# angles are compared past ±90°; the tie rod's direction cosines over [-1, 1] (they enter linearly).  (54) with
# the wheel's axis y_r the spindle (10), as the print has it (its other terms hold at any α, σ, ε, α_K).
_KINGPIN = [*kingpin.paper_equilibrium()[:5], kingpin.paper_equilibrium(wheel_on_spindle=True)[5]]

# Frames and unit vectors are compared past ±90°: they hold at every angle.
ANY_ANGLE = Domain(*symbols.ANY_ANGLE)
_OA = geometry.distance(sympy.zeros(3, 1), point("a"))

# Where the printed single-argument forms of (8) are valid (the wheel heading within ±90° of x_R):
# compared wider than the physical domain, steer to ±57°, camber, roll and pitch to ±17°.
_ROAD_DOMAIN = {frames.alpha: Domain(-1.0, 1.0), frames.sigma: Domain(-0.3, 0.3),
                frames.psi: Domain(-0.3, 0.3), frames.phi: Domain(-0.3, 0.3)}
_KINGPIN_SAMPLE = {**{sym(n): ANY_ANGLE for n in ("alpha", "sigma", "lam", "theta_K", "theta_L", "phi_L", "theta_oa",
                                                    "theta_U", "phi_U", "theta_bc", "eps", "alpha_K", "phi_kh")},
                   **{sym(n): Domain(-1.0, 1.0) for n in ("lambda_I", "mu_I", "nu_I")}}
