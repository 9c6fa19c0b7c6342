"""Kernel specs: data, not code.  One spec per kernel; the templates turn them into files.

A spec names the kernel, its ordered inputs (code names from the symbol
table, so each carries its meaning and unit), its output shape and unit, the
equation numbers it implements, and the SymPy expression it evaluates.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from derive.model import closure, frames, geometry
from derive.symbols import BY_NAME, sym


# Point inputs: a kernel argument that is a point of the paper, passed as a (..., 3) array of its
# xyz coordinates (own side's body frame, metres).  name -> (its three symbol-table components, what it is)
# (A point's name may also be a scalar of the table: a of (12) is a length, a of spring_seat the point A.)
POINTS = {
    "a": (("x_a", "y_a", "z_a"), "lower ball joint A (outer end of the lower arm)"),
    "h": (("x_h", "y_h", "z_h"), "tie-rod end H on the knuckle arm"),
    "i": (("x_i", "y_i", "z_i"), "inner tie-rod end I (on the steering linkage)"),
    "p": (("x_p", "y_p", "z_p"), "spring seat P on the lower arm (lower end of the shock absorber)"),
    "q": (("x_q", "y_q", "z_q"), "upper end Q of the shock absorber, fixed in the body"),
    "c": (("x_c", "y_c", "z_c"), "upper arm's pivot C, the foot of B on the upper arm's axis"),
}


@dataclass(frozen=True)
class KernelSpec:
    name: str
    equations: tuple[int, ...]
    summary: str
    inputs: tuple[str, ...]  # symbol-table code names, in call order
    expr: object  # sympy.Matrix of out_shape, or a scalar Expr
    out_shape: tuple[int, ...]
    out_unit: str
    out_doc: str
    input_notes: dict = None  # input name -> meaning, where the kernel's reading differs from the table's
    points: tuple[str, ...] = ()  # the inputs that are points (POINTS), passed as (..., 3) arrays
    # Where the tests sample it, for kernels whose inputs are only meaningful together (the closure's
    # geometry, near a real corner): input component -> (lo, hi).  Others use the audit's domains.
    sample: dict = None
    # For a kernel that solves a linear system J x = b: J (SymPy, in the kernel's inputs).  Its accuracy is
    # bounded by J's condition number, not by a few ulp, and the tests measure it so.
    solves: object = None

    @property
    def components(self) -> tuple[str, ...]:
        """The inputs with every point spelled out as its three coordinates: the scalars the
        expression is a function of, in call order."""
        return tuple(c for n in self.inputs for c in (POINTS[n][0] if n in self.points else (n,)))

    @property
    def symbols(self):
        return tuple(sym(n) for n in self.components)

    def width(self, name: str) -> int:
        """Doubles per sample of input ``name``: 3 for a point, 1 for a scalar."""
        return 3 if name in self.points else 1

    def pack(self, values):
        """Call arguments from one array per component (``components`` order): points stacked
        along a last axis of length 3."""
        import numpy

        values, out = list(values), []
        for n in self.inputs:
            k = self.width(n)
            out.append(numpy.stack(numpy.broadcast_arrays(*values[:k]), axis=-1) if k == 3 else values[0])
            values = values[k:]
        return out

    @property
    def has_side(self) -> bool:
        return "u" in self.inputs

    @property
    def outputs(self) -> list:
        """The output expressions, row-major."""
        if self.out_shape == ():
            return [self.expr]
        return list(sympy.Matrix(self.expr))

    @property
    def n_out(self) -> int:
        return len(self.outputs)

    def input_doc(self, name: str) -> str:
        if name in self.points:
            comps, what = POINTS[name]
            return f"{name}: (..., 3) {what}, ({', '.join(comps)}) in the xyz frame of its side [m]"
        s = BY_NAME[name]
        meaning = (self.input_notes or {}).get(name, s.meaning)
        return f"{name}: {meaning} [{s.unit}]"

    def check(self):
        free = set().union(*(sympy.sympify(e).free_symbols for e in self.outputs))
        extra = free - set(self.symbols)
        if extra:
            raise ValueError(f"kernel {self.name}: expression uses symbols not among its inputs: {sorted(map(str, extra))}")
        unknown = [n for n in self.inputs if n not in (POINTS if n in self.points else BY_NAME)]
        if unknown or not set(self.points) <= set(self.inputs):
            raise ValueError(f"kernel {self.name}: inputs neither in the symbol table nor declared points: "
                             f"{unknown or sorted(set(self.points) - set(self.inputs))}")
        if self.out_shape not in ((), (3,), (3, 3)):
            raise ValueError(f"kernel {self.name}: unsupported output shape {self.out_shape}")
        return self


_CONTACT_X = ("x coordinate (xyz frame of the wheel system) of the tyre contact centre: E' of (30) "
              "with the tyre deformed, E without")
_CONTACT_Y = "y coordinate (xyz frame, outward) of the tyre contact centre: E' of (30), or E"


def _contact(expr):
    """The kernels take the contact centre as x_e, y_e (E' or E, the caller's choice)."""
    return expr.xreplace({geometry.x_e_p: sym("x_e"), geometry.y_e_p: sym("y_e")})


# The closure's inputs: its unknowns, the design geometry in the paper's terms (frontwheel.geometry.describe)
# and the travel / steering inputs.
_CLOSURE_GEOMETRY = ("theta_L", "phi_L", "l_L", "c", "theta_U", "phi_U", "l_U", "l_B", "l_J", "l_K", "eps", "d_JK",
                     "l_G", "l_GH", "phi_kh", "i", "l_I")
_CLOSURE_NOTES = {"i": "inner tie-rod joint I of the state (moved by the steering input), xyz [m]",
                  "z_k": "the wheel centre's height z_K that the travel input asks for [m]",
                  "z_a": "the lower ball joint's height z_A that the travel input asks for [m]",
                  "alpha_K": "kingpin rotation angle of the current iterate (left positive, like α) [rad]",
                  "theta_oa": "lower arm's angle (2) of the current iterate [rad]",
                  "theta_bc": "upper arm's angle (3) of the current iterate [rad]",
                  "r": "tyre radius [m]"}
# Near the shipped corners: arms 0.2-0.5 m, the kingpin 0.3-0.55 m, tie rod 0.3-0.45 m.
_CLOSURE_SAMPLE = {
    "theta_oa": (-0.1, 0.35), "theta_bc": (-0.2, 0.2), "alpha_K": (-0.5, 0.5),
    "theta_L": (-0.2, 0.05), "phi_L": (-0.05, 0.05), "l_L": (0.32, 0.5), "x_c": (-0.1, 0.0), "y_c": (0.05, 0.15),
    "z_c": (0.3, 0.4), "theta_U": (-0.3, -0.1), "phi_U": (-0.05, 0.2), "l_U": (0.22, 0.3), "l_B": (0.33, 0.52),
    "l_J": (0.1, 0.25), "l_K": (0.06, 0.25), "eps": (1.35, 1.4), "d_JK": (-0.02, 0.02), "l_G": (0.1, 0.25),
    "l_GH": (0.13, 0.16), "phi_kh": (1.2, 1.6), "x_i": (-0.25, -0.2), "y_i": (0.1, 0.15), "z_i": (0.1, 0.2),
    "l_I": (0.35, 0.42), "z_k": (-0.15, 0.15), "z_a": (-0.15, 0.05), "r": (0.3, 0.47), "u": (1.0, 1.0),
}


def _closure_specs():
    q = ("theta_oa", "theta_bc", "alpha_K")
    step_doc = "(...,3) Newton step (Δθ_oa, Δθ_bc, Δα_K) solving J Δ = -r (Cramer's rule); NaN where J is singular"
    for mode, target, what in (("wheel", "z_k", "the wheel centre's height"), ("ball", "z_a", "the lower ball joint's height")):
        ins = q + _CLOSURE_GEOMETRY + (target, "u")
        yield KernelSpec(f"closure_residual_{mode}", (2, 3, 6, 10),
                         f"Linkage closure, travel given as {what}: residuals of the three constraints.",
                         ins, closure.residual(mode), (3,), "m",
                         f"(...,3) residuals: {what} minus its target, |AB| - l_B, |HI| - l_I",
                         _CLOSURE_NOTES, points=("c", "i"), sample=_CLOSURE_SAMPLE)
        yield KernelSpec(f"closure_step_{mode}", (2, 3, 6, 10),
                         f"Linkage closure, travel given as {what}: one Newton step of the three constraints.",
                         ins, closure.newton_step(mode), (3,), "rad", step_doc,
                         _CLOSURE_NOTES, points=("c", "i"), sample=_CLOSURE_SAMPLE, solves=closure.jacobian(mode))
    ins = q + _CLOSURE_GEOMETRY + ("z_k", "u")
    yield KernelSpec("closure_jacobian", (2, 3, 6, 10),
                     "Linkage closure (travel as the wheel centre's height): Jacobian of the residuals.",
                     ins, closure.jacobian("wheel"), (3, 3), "m/rad",
                     "(...,3,3) ∂(residual_i)/∂(θ_oa, θ_bc, α_K)_j", _CLOSURE_NOTES, points=("c", "i"),
                     sample=_CLOSURE_SAMPLE)
    up = q + ("theta_L", "phi_L", "l_L", "c", "theta_U", "phi_U", "l_U", "l_J", "l_K", "eps", "d_JK", "u")
    yield KernelSpec("closure_wheel", (2, 3, 6, 10),
                     "A state's wheel: the wheel centre K, the contact centre E and the spindle's direction.",
                     up + ("r",), closure.wheel_points(), (3, 3), "m",
                     "(...,3,3) rows: K [m], E [m] (one tyre radius below K in the wheel plane), unit spindle s [1]",
                     _CLOSURE_NOTES, points=("c",), sample=_CLOSURE_SAMPLE)
    yield KernelSpec("closure_spindle_rates", (2, 3, 6, 10),
                     "A state's spindle direction, differentiated: ∂s/∂(θ_oa, θ_bc, α_K).",
                     up, closure.spindle_rates(), (3, 3), "1/rad", "(...,3,3) ∂s_i/∂q_j",
                     _CLOSURE_NOTES, points=("c",), sample=_CLOSURE_SAMPLE)
    yield KernelSpec("closure_joints", (2, 3, 6, 10), "A state's ball joints A, B and tie-rod end H.",
                     q + ("theta_L", "phi_L", "l_L", "c", "theta_U", "phi_U", "l_U", "l_G", "l_GH", "phi_kh", "u"),
                     closure.joints(), (3, 3), "m", "(...,3,3) rows: A, B, H in xyz [m]", _CLOSURE_NOTES,
                     points=("c",), sample=_CLOSURE_SAMPLE)


_MATRIX_DOC = "(...,3,3) matrix mapping body coordinates (x, y, z) to the frame's coordinates"

SPECS = tuple(
    k.check()
    for k in (
        KernelSpec("road_frame", (1,), "Body -> road frame (m_R): pitch φ about y, then roll ψ about x_R.",
                   ("psi", "phi", "u"), frames.road_frame(), (3, 3), "1", _MATRIX_DOC + " x_R y_R z_R"),
        KernelSpec("lower_arm_frame", (2,), "Body -> lower-arm frame (m_L): θ_L about z, φ_L about y'_L, θ_oa about x_L.",
                   ("theta_L", "phi_L", "theta_oa"), frames.lower_arm_frame(), (3, 3), "1",
                   _MATRIX_DOC + " x_L y_L z_L"),
        KernelSpec("upper_arm_frame", (3,), "Body -> upper-arm frame (m_U): θ_U about z, φ_U about y'_U, θ_bc about x_U.",
                   ("theta_U", "phi_U", "theta_bc"), frames.upper_arm_frame(), (3, 3), "1",
                   _MATRIX_DOC + " x_U y_U z_U"),
        KernelSpec("wheel_frame", (4,), "Body -> wheel frame (m_r): steer α about z, then camber σ about x_r.",
                   ("alpha", "sigma", "u"), frames.wheel_frame(), (3, 3), "1", _MATRIX_DOC + " x_r y_r z_r"),
        KernelSpec("kingpin_theta_K", (5,), "Kingpin angle θ_K about y_K from caster γ and inclination λ: tan θ_K = tan γ cos λ.",
                   ("gamma", "lam"), frames.kingpin_theta_K(), (), "rad",
                   "θ_K in radians, atan2(sin γ cos λ, cos γ) (the two-argument form of (5), |γ| < 90°)"),
        KernelSpec("kingpin_frame", (6,), "Body -> kingpin frame (m_K): λ about x, then θ_K about y_K.",
                   ("lam", "theta_K"), frames.kingpin_frame(), (3, 3), "1", _MATRIX_DOC + " x_K y_K z_K"),
        KernelSpec("wheel_from_road", (7,), "Road -> wheel frame, (m_r)(m_R)^-1 = (m_r)(m_R)^T.",
                   ("alpha", "sigma", "psi", "phi", "u"), frames.wheel_from_road(), (3, 3), "1",
                   "(...,3,3) matrix mapping road coordinates (x_R, y_R, z_R) to wheel coordinates (x_r, y_r, z_r)"),
        KernelSpec("ground_steer_angle", (8,), "Ground steer angle α_R: the wheel's heading on the road, left positive on both wheels.",
                   ("alpha", "sigma", "psi", "phi", "u"), geometry.ground_steer_angle(), (), "rad",
                   "α_R in radians, the heading of the wheel plane's trace on the road plane from x_R, left positive (like α)"),
        KernelSpec("ground_camber", (9,), "Ground camber σ_R: the spindle's inclination to the road plane, top outward positive.",
                   ("alpha", "sigma", "psi", "phi", "u"), geometry.ground_camber(), (), "rad",
                   "σ_R in radians, against the road plane (σ is against the body); top outward positive on both wheels"),
        KernelSpec("spindle_direction_kingpin", (10,),
                   "Unit wheel spindle J→K in the kingpin frame: (-u sin ε sin α_K, sin ε cos α_K, -cos ε).",
                   ("eps", "alpha_K", "u"), geometry.spindle_direction_kingpin(), (3,), "1",
                   "(...,3) direction cosines (λ, μ, ν) of the spindle in x_K y_K z_K"),
        KernelSpec("kingpin_rotation_angle", (11,),
                   "Kingpin rotation angle α_K that gives the steer angle α (wheel plane normal to the spindle (10)).",
                   ("alpha", "lam", "theta_K", "eps", "u"), geometry.kingpin_rotation_angle(), (), "rad",
                   "α_K in radians, left positive like α; NaN where no rotation about the kingpin reaches α"),
        KernelSpec("contact_travel_angle", (12,),
                   "Direction of travel θ_W of the contact centre from the body's heading, in the road plane, left positive.",
                   ("V", "beta", "yaw_rate", "a", "c", "x_e", "y_e", "psi", "phi", "u"),
                   _contact(geometry.contact_travel_angle(exact=True)), (), "rad",
                   "θ_W in radians (exact: with the second-order yaw term (12) drops)",
                   {"x_e": _CONTACT_X, "y_e": _CONTACT_Y}),
        KernelSpec("wheel_spin_rate", (13,), "Wheel spin rate ω for rolling without slip: ω r_e = V_F cos β_F (corrected (13)).",
                   ("V_F", "beta_F", "r_e"), geometry.wheel_spin_rate(), (), "rad/s",
                   "ω in rad/s; the printed (13), ω r_e cos β_F = V_F, is an erratum (see the audit)"),
        KernelSpec("contact_speed", (14,), "Speed V_F of the contact centre: its longitudinal velocity times sec θ_W.",
                   ("V", "beta", "yaw_rate", "c", "y_e", "phi", "theta_W", "u"), _contact(geometry.contact_speed()), (),
                   "m/s", "V_F in m/s", {"y_e": _CONTACT_Y}),
        KernelSpec("lower_arm_angle", (16,), "Lower arm's angle θ_oa to the x_L y'_L plane, from its ball joint A.",
                   ("x_a", "y_a", "z_a", "theta_L", "phi_L", "l_L"), geometry.lower_arm_angle(), (), "rad",
                   "θ_oa in radians (the third angle of (2)); NaN where |A's offset| exceeds l_L"),
        KernelSpec("upper_arm_angle", (17,), "Upper arm's angle θ_bc to the x_U y'_U plane, from its ball joint B and pivot C.",
                   ("x_b", "y_b", "z_b", "x_c", "y_c", "z_c", "theta_U", "phi_U", "l_U"), geometry.upper_arm_angle(), (),
                   "rad", "θ_bc in radians (the third angle of (3)); NaN where the offset exceeds l_U"),
        KernelSpec("front_slip_angle", (15,), "Front-wheel slip angle β_F = α_R - θ_W.",
                   ("alpha_R", "theta_W"), geometry.front_slip_angle(), (), "rad",
                   "β_F in radians: heading on the road minus the contact centre's direction of travel"),
        KernelSpec("tie_rod_direction", (18,), "Direction cosines (λ_I, μ_I, ν_I) of the tie rod, positive from H to I.",
                   ("h", "i"), geometry.tie_rod_direction(), (3,), "1",
                   "(...,3) unit vector (I - H) / |I - H| in xyz; NaN where H and I coincide", points=("h", "i")),
        KernelSpec("spring_direction", (19,), "Direction cosines (λ_S, μ_S, ν_S) of the shock absorber, positive from P to Q.",
                   ("p", "q"), geometry.spring_direction(), (3,), "1",
                   "(...,3) unit vector (Q - P) / |Q - P| in xyz; NaN where P and Q coincide", points=("p", "q")),
        KernelSpec("spring_length", (20,), "Length l_S of the shock absorber (suspension spring) PQ.",
                   ("p", "q"), geometry.spring_length(), (), "m", "l_S = |Q - P| in metres", points=("p", "q")),
        KernelSpec("spring_deflection", (21,), "Deflection δ = l_S(0) - l_S of the suspension spring, compression positive.",
                   ("l_s0", "l_s"), geometry.spring_deflection(), (), "m", "δ in metres, positive when compressed"),
        KernelSpec("spring_seat", (22,), "Spring seat P on the lower arm: on OA at l_P from the pivot O, P = (l_P / l_L) A.",
                   ("a", "l_P", "l_L"), geometry.spring_seat(), (3,), "m",
                   "(...,3) coordinates of P in xyz (O is the origin; l_L = |OA|, the lower arm's length)", points=("a",)),
    )
    + tuple(_closure_specs())
)
