"""What the model derives for each equation number, and which kernels implement it.

The audit compares each printed form (``derive/paper``) with the derived
form of the same name here.  A ``relation`` form is checked by substituting
the derived solution into the printed relation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from derive.compare import Domain
from derive.model import frames, geometry, gyro, motion, point, wheel
from derive import symbols
from derive.symbols import BY_NAME, sym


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
    # form -> (the derived form with the paper's deliberate approximation, what is dropped)
    approximations: dict = field(default_factory=dict)
    # symbol -> (its value, where the text defines it): substituted into the printed forms before they
    # are compared (l_I of (18) is "the length of the tie rod", |HI|)
    given: dict = field(default_factory=dict)

    @property
    def kernels(self) -> tuple[str, ...]:
        """The kernels that implement this equation: every spec that cites it (derive/kernels.py)."""
        from derive.kernels import SPECS

        return tuple(k.name for k in SPECS if self.number in k.equations)

    @property
    def domains(self) -> dict:
        """{symbol: Domain} for every variable of the forms that the symbol table gives a domain,
        with this derivation's stated ``sample`` over it."""
        free = set()
        for f in self.forms.values():
            # a relation's solved symbols are substituted, not sampled
            free |= set().union(*(v.free_symbols for v in f.values())) if isinstance(f, dict) else f.free_symbols
        for approx, _ in self.approximations.values():
            free |= approx.free_symbols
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
               approximations={"value": (geometry.contact_travel_angle(exact=False),
                                         "the yaw term -u θ̇ (c + y'_e) sin ψ sin φ of the lateral velocity "
                                         "(second order in roll and pitch)")}),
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

        # §4.1 the wheel's rotation, (37)-(40) (derive/model/motion.py)

        # §4.2 the gyroscopic moments, (41)-(48) (derive/model/gyro.py)
        derivation(41, gyro.steer_gyro_magnitude,
               "the η component of -u (α̇_K × H_α) for two vectors of the ξζ plane, in the triad ξ, η = ζ × ξ, ζ",
               definition=True),
        derivation(42, gyro.steer_gyro_moment,
               "-u (α̇_K × H_α) on η, α̇_K along the kingpin, the spin u ω along the spindle at ε, H_α from J_W, J'_W",
               {"value": gyro.steer_gyro_moment(), **gyro.steer_components()}, quantity="M_a"),
        derivation(43, gyro.steer_gyro_direction,
               "η (the wheel plane's trace on the plane through K normal to the kingpin) through (6) and (4); "
               "μ where α, σ are those α_K gives",
               {"relation_plane": gyro.wheel_plane_points(), "relation_line": gyro.intersection_points(),
                "lambda": _STEER_DIRECTION[0], "nu": _STEER_DIRECTION[2]}),
        derivation(44, gyro.roll_gyro_magnitude,
               "the η' component of -u (ψ̇ × H_ψ) for two vectors of the ξ'ζ' plane, in the triad ξ', η' = ζ' × ξ', ζ'",
               definition=True),
        derivation(45, gyro.roll_gyro_moment,
               "the roll rate ψ̇ along x and H_ψ (J_W, J'_W, the spin u ω along the spindle of (10), (6)) projected "
               "on ξ', ζ'", {**gyro.roll_components(), "Gamma": gyro.roll_gamma()}),
        derivation(46, gyro.roll_gyro_moment, "-u (ψ̇ × H_ψ) projected on η', ψ̇ along x, H_ψ as in (45)",
               {"value": gyro.roll_gyro_moment(), "Gamma": gyro.roll_gamma()}, quantity="M_psi"),
        derivation(47, gyro.roll_gyro_direction_body, "η' = ζ' × x / |ζ' × x|, the downward normal of the plane "
               "of the spindle and x, with the spindle of (10) through (6)",
               {"mu": _ROLL_DIRECTION_BODY[1], "nu": _ROLL_DIRECTION_BODY[2], "Gamma": gyro.roll_gamma()}),
        derivation(48, gyro.roll_gyro_direction, "η' of (47) through (4); μ where α, σ are those α_K gives; "
               "Γ = |ζ' × x|^2", {"lambda": _ROLL_DIRECTION[0], "nu": _ROLL_DIRECTION[2],
                                  "Gamma": gyro.roll_gamma()}),

    ]
    return {d.number: d for d in items}


# §4.2: the gyroscopic moments' directions (all inputs free) and Γ of (48), which (45)-(47) use
_STEER_DIRECTION = gyro.steer_gyro_direction()
_ROLL_DIRECTION = gyro.roll_gyro_direction()
_ROLL_DIRECTION_BODY = gyro.roll_gyro_direction_body()

# Frames and unit vectors are compared past ±90°: they hold at every angle.
ANY_ANGLE = Domain(*symbols.ANY_ANGLE)
_OA = geometry.distance(sympy.zeros(3, 1), point("a"))

# Where the printed single-argument forms of (8) are valid (the wheel heading within ±90° of x_R):
# compared wider than the physical domain, steer to ±57°, camber, roll and pitch to ±17°.
_ROAD_DOMAIN = {frames.alpha: Domain(-1.0, 1.0), frames.sigma: Domain(-0.3, 0.3),
                frames.psi: Domain(-0.3, 0.3), frames.phi: Domain(-0.3, 0.3)}
