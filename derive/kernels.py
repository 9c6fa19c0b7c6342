"""Kernel specs, made from their model functions.

A model function that is its equation's kernel says so where it registers the equation (``kernel=`` of
``derive.model.equation``); this module makes the specs of those, and of the kernels that are no one
equation's (the member loads' solution and system, the closure's family).  A spec's interface is its model
function's (``derive.model.symbolic``): the parameters are its inputs in call order (symbol-table names, so
each carries its meaning, unit and physical domain), the function's name is the kernel's, the first line of
its docstring the summary, and its return annotation names the output in the symbol table (meaning and
unit).  ``kernel()`` adds only what the function cannot say (its registration's options): the equations the
kernel implements, a remark on its result, where its tests sample wider than the physical domain.  The
closure's kernels share one argument list and override it (``_closure_specs``).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import sympy

from derive import dag
from derive.model import closure, loads, registered
from derive.symbols import ANY_ANGLE, BY_NAME, POINTS, sym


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
    # For kernels whose inputs are only meaningful together (the closure's geometry, near a real corner):
    # input component -> (lo, hi), replacing the symbol table's domains.  Others: None.
    sample: dict = None
    # For a kernel that solves a linear system J x = b: J (SymPy, in the kernel's inputs).  Its accuracy is
    # bounded by J's condition number, not by a few ulp, and the tests measure it so.
    solves: object = None
    # Valid for angles of any size (rotation matrices and what is built from them alone): the tests
    # sample its angles over ANY_ANGLE and through the argument reduction up to 1e5 rad.
    any_angle: bool = False
    # Where the tests sample an input wider (or narrower) than its domain, for this kernel: name -> (lo, hi).
    widen: dict = None
    # What the output is, in the symbol table: one name per output value (each with its mirror parity),
    # one point's name, or one matrix's name (a frame); empty where the table has no row for it.
    returns: tuple[str, ...] = ()
    # A kernel written as a straight-line program (derive.program): its assignments (symbol, expression) in order,
    # each in the inputs and the symbols before it; ``expr`` is then in the inputs and these symbols.
    lets: tuple = ()
    # Where the outputs have no rows of the table but a parity each all the same ("even" or "odd", row-major): the
    # equations of motion's, from their coordinates'.
    parities: tuple[str, ...] = ()

    @property
    def components(self) -> tuple[str, ...]:
        """The inputs with every point spelled out as its three coordinates: the scalars the
        expression is a function of, in call order."""
        return tuple(c for n in self.inputs for c in (POINTS[n].components if n in self.points else (n,)))

    @property
    def symbols(self):
        return tuple(sym(n) for n in self.components)

    def domain(self, name: str) -> tuple[float, float]:
        """Where component ``name`` lives physically: the kernel's joint sample, else the symbol table's."""
        if self.sample and name in self.sample:
            return self.sample[name]
        return BY_NAME[name].domain

    def test_range(self, name: str) -> tuple[float, float]:
        """Where the tests sample component ``name``: as the kernel widens it, else its domain."""
        if self.widen and name in self.widen:
            return self.widen[name]
        if self.any_angle and BY_NAME[name].unit == "rad":
            return ANY_ANGLE
        return self.domain(name)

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
            p = POINTS[name]
            return f"{name}: (..., 3) {p.meaning}, ({', '.join(p.components)}) in {p.frame} [m]"
        s = BY_NAME[name]
        meaning = (self.input_notes or {}).get(name, s.meaning)
        return f"{name}: {meaning} [{s.unit}]"

    def inputs_of(self, exprs) -> list:
        """For each expression (in the inputs and the ``lets``), the inputs it depends on (through the lets)."""
        deps = {}
        for s, e in self.lets:
            deps[s] = frozenset().union(*(deps.get(v, {v}) for v in e.free_symbols))
        return [frozenset().union(*(deps.get(v, {v}) for v in sympy.sympify(e).free_symbols)) for e in exprs]

    def check(self):
        free = dag.free_symbols(*self.outputs, *(e for _, e in self.lets)) - {s for s, _ in self.lets}
        extra = free - set(self.symbols)
        if extra:
            raise ValueError(f"kernel {self.name}: expression uses symbols not among its inputs: {sorted(map(str, extra))}")
        unknown = [n for n in self.inputs if n not in (POINTS if n in self.points else BY_NAME)]
        if unknown or not set(self.points) <= set(self.inputs):
            raise ValueError(f"kernel {self.name}: inputs neither in the symbol table nor declared points: "
                             f"{unknown or sorted(set(self.points) - set(self.inputs))}")
        if len(self.out_shape) > 2 or 0 in self.out_shape or len(self.outputs) != max(1, sympy.prod(self.out_shape)):
            raise ValueError(f"kernel {self.name}: unsupported output shape {self.out_shape} (a scalar, a vector "
                             "or a matrix, none of its dimensions empty)")
        undefined = [c for c in self.components if c != "u" and self.domain(c) is None]
        if undefined:
            raise ValueError(f"kernel {self.name}: no physical domain for {undefined} (derive.symbols.DOMAINS)")
        return self


def _shape(expr) -> tuple[int, ...]:
    """A kernel's output shape: () for a scalar, (n,) for a column, (m, n) for a matrix."""
    if not isinstance(expr, sympy.MatrixBase):
        return ()
    return expr.shape[:1] if expr.shape[1:] == (1,) else expr.shape


def _output(model, shape):
    """(unit, doc) of a model function's result, from the symbol table.  Outputs of several units (the
    member loads: forces and moments) have each its unit in the doc, and the unit lists them in order."""
    outs = model.outputs
    if len(outs) == 1 and outs[0] in POINTS:
        p = POINTS[outs[0]]
        return "m", f"(...,3) the {p.meaning}, ({', '.join(p.components)}) in {p.frame}"
    units = [BY_NAME[n].unit for n in outs]
    prefix = "(...," + ",".join(map(str, shape)) + ") " if shape else ""
    if len(set(units)) == 1:
        return units[0], prefix + "; ".join(BY_NAME[n].meaning.rstrip(".") for n in outs)
    return (", ".join(dict.fromkeys(units)),
            prefix + "; ".join(f"{n} [{BY_NAME[n].unit}]: {BY_NAME[n].meaning.rstrip('.')}" for n in outs))


def kernel(model, *equations, name=None, note="", rename=None, notes=None, any_angle=False, widen=None, **options):
    """The spec of the kernel that evaluates model function ``model`` (with its keyword ``options``).

    equations: the numbers it implements; note: a remark on its result (where it is NaN, which form
    it is); rename: {model name: kernel argument name} where the kernel's argument reads wider than the
    model's symbol (x'_e of (12) -> x_e: E' or E); notes: {input: meaning} for such arguments;
    any_angle / widen: where the tests sample wider than the physical domain (KernelSpec)."""
    rename = rename or {}
    expr = model(**options)
    expr = dag.xreplace(expr, {sym(a): sym(b) for a, b in rename.items()})
    shape = _shape(expr)
    unit, doc = _output(model, shape)
    return KernelSpec(name or model.__name__, tuple(equations), model.summary,
                      tuple(rename.get(n, n) for n in model.inputs), expr, shape, unit,
                      (doc.rstrip(".") + f"; {note}" if note else doc), notes, model.points,
                      any_angle=any_angle, widen=widen, returns=model.outputs).check()


# The closure's inputs: its unknowns, the design geometry in the paper's terms (frontwheel.geometry.describe)
# and the travel / steering inputs.
_CLOSURE_GEOMETRY = ("theta_L", "phi_L", "l_L", "c", "theta_U", "phi_U", "l_U", "l_B", "l_J", "l_K", "eps", "d_JK",
                     "l_G", "l_GH", "phi_kh", "i", "l_I")
_CLOSURE_NOTES = {"i": "inner tie-rod joint I of the state (moved by the steering input), xyz",
                  "z_k": "the wheel centre's height z_K that the travel input asks for",
                  "z_a": "the lower ball joint's height z_A that the travel input asks for",
                  "alpha_K": "kingpin rotation angle of the current iterate (left positive, like α)",
                  "theta_oa": "lower arm's angle (2) of the current iterate",
                  "theta_bc": "upper arm's angle (3) of the current iterate",
                  "r": "tyre radius"}
# Near the shipped corners, where the closure's inputs make a corner together: the symbol table's
# domains, narrowed where one corner's geometry ties them (arms 0.2-0.5 m, the kingpin 0.33-0.52 m, the
# tie rod 0.35-0.42 m, the upper pivot above and behind O).
_CLOSURE_NARROW = {
    "theta_oa": (-0.1, 0.35), "theta_bc": (-0.2, 0.2), "alpha_K": (-0.5, 0.5),
    "theta_L": (-0.2, 0.05), "phi_L": (-0.05, 0.05), "l_L": (0.32, 0.5), "x_c": (-0.1, 0.0),
    "z_c": (0.3, 0.4), "theta_U": (-0.3, -0.1), "phi_U": (-0.05, 0.2), "l_U": (0.22, 0.3), "l_B": (0.33, 0.52),
    "eps": (1.35, 1.4), "l_GH": (0.13, 0.16), "x_i": (-0.25, -0.2), "y_i": (0.1, 0.15), "z_i": (0.1, 0.2),
    "l_I": (0.35, 0.42), "z_a": (-0.15, 0.05), "r": (0.3, 0.47), "u": (1.0, 1.0),
}
_CLOSURE_SAMPLE = {**{c: BY_NAME[c].domain
                      for n in ("theta_oa", "theta_bc", "alpha_K") + _CLOSURE_GEOMETRY + ("z_k", "r", "p_L", "q")
                      for c in (POINTS[n].components if n in ("c", "i", "p_L", "q") else (n,))}, **_CLOSURE_NARROW}


def _closure_kernel(name, summary, expr, inputs, unit, doc, points=("c", "i"), solves=None):
    """A kernel of the closure's family: the argument list and the sampling are the family's."""
    return KernelSpec(name, (2, 3, 6, 10), summary, inputs, expr, _shape(expr), unit, doc, _CLOSURE_NOTES, points,
                      _CLOSURE_SAMPLE, solves).check()


def _closure_specs():
    q = ("theta_oa", "theta_bc", "alpha_K")
    step_doc = "(...,3) Newton step (Δθ_oa, Δθ_bc, Δα_K) solving J Δ = -r (Cramer's rule); NaN where J is singular"
    for mode, target, what in (("wheel", "z_k", "the wheel centre's height"), ("ball", "z_a", "the lower ball joint's height")):
        ins = q + _CLOSURE_GEOMETRY + (target, "u")
        yield _closure_kernel(f"closure_residual_{mode}",
                              f"Linkage closure, travel given as {what}: residuals of the three constraints.",
                              closure.residual(mode), ins, "m",
                              f"(...,3) residuals: {what} minus its target, |AB| - l_B, |HI| - l_I")
        yield _closure_kernel(f"closure_check_{mode}",
                              f"Linkage closure, travel given as {what}: residuals and assembly branch of a state.",
                              closure.check(mode), ins, "m, m^3/rad^3, m/rad",
                              f"(...,6) the residuals ({what} minus its target, |AB| - l_B, |HI| - l_I) [m], "
                              "det J [m^3/rad^3], J_11 = ∂|AB|/∂θ_bc and J_22 = ∂|HI|/∂α_K [m/rad]")
        yield _closure_kernel(f"closure_step_{mode}",
                              f"Linkage closure, travel given as {what}: one Newton step of the three constraints.",
                              closure.newton_step(mode), ins, "rad", step_doc, solves=closure.jacobian(mode))
    yield _closure_kernel("closure_jacobian",
                          "Linkage closure (travel as the wheel centre's height): Jacobian of the residuals.",
                          closure.jacobian("wheel"), q + _CLOSURE_GEOMETRY + ("z_k", "u"), "m/rad",
                          "(...,3,3) ∂(residual_i)/∂(θ_oa, θ_bc, α_K)_j")
    up = q + ("theta_L", "phi_L", "l_L", "c", "theta_U", "phi_U", "l_U", "l_J", "l_K", "eps", "d_JK", "u")
    yield _closure_kernel("closure_wheel",
                          "A state's wheel: the wheel centre K, the contact centre E and the spindle's direction.",
                          closure.wheel_points(), up + ("r",), "m, 1",
                          "(...,3,3) rows: K [m], E [m] (one tyre radius below K in the wheel plane), unit spindle s [1]",
                          points=("c",))
    yield _closure_kernel("closure_spindle_rates", "A state's spindle direction, differentiated: ∂s/∂(θ_oa, θ_bc, α_K).",
                          closure.spindle_rates(), up, "1/rad", "(...,3,3) ∂s_i/∂q_j", points=("c",))
    yield _closure_kernel("closure_joints", "A state's ball joints A, B and tie-rod end H.", closure.joints(),
                          q + ("theta_L", "phi_L", "l_L", "c", "theta_U", "phi_U", "l_U", "l_G", "l_GH", "phi_kh", "u"),
                          "m", "(...,3,3) rows: A, B, H in xyz", points=("c",))
    names = [f"{p}_{c}" for p in closure.OUTPUT_POINTS for c in "xyz"] + list(closure.OUTPUT_SCALARS)
    yield _closure_kernel("closure_outputs", "A solved state's points, angles and lengths, in one pass.",
                          closure.outputs(), up + ("l_G", "l_GH", "phi_kh", "i", "p_L", "q", "r"), "m, 1, rad",
                          f"(...,{len(names)}) {', '.join(names)}: points in xyz [m], the spindle unit [1], angles [rad], "
                          "lengths [m] (frontwheel.closure.OUTPUTS)", points=("c", "i", "p_L", "q"))


def _motion_specs():
    """The equations of motion of one wheel system (derive/model/eom.py) at a solved state of the closure: [M | f],
    and the Jacobian of M q̈ - f in the coordinates, their rates and the road's inputs, with the steering held (the
    tie rod rigid) and with it free (the tie rod compliant).  Straight-line programs (``lets``); the outputs'
    parities from the coordinates' (M_ij: q_i's times q_j's; f_i: q_i's)."""
    from derive.model import eom

    parity = {"even": 1, "odd": -1}
    for steering, name, what in ((False, "eom_held", "the steering held (the tie rod rigid): q = (z_k, φ_W)"),
                                 (True, "eom_steered", "the steering free (the tie rod compliant, k_I): "
                                                       "q = (z_k, α_K, φ_W)")):
        acc = eom.ACCELERATIONS[steering]
        n = len(acc)
        p = [parity[BY_NAME[a].parity] for a in acc]
        rates = eom.RATES[steering]
        geometry = _CLOSURE_GEOMETRY + ("p_L", "q", "r")
        inputs = ("theta_oa", "theta_bc", "alpha_K") + rates + ("z_road", "z_road_dot") + geometry
        params = eom.PARAMETERS[steering] + ("u",)
        accs = " ".join(acc)
        for jacobian in (False, True):
            lets, out = eom.kernel_lets(steering, jacobian)
            if jacobian:
                cols = eom.COORDINATES[steering] + rates + ("z_road", "z_road_dot")
                pc = [parity[BY_NAME[c].parity] for c in cols]
                par = [p[i] * pc[j] for i in range(n) for j in range(len(cols))]
                summary = (f"The equations of motion of one wheel system, {what.split(':')[0]}: the Jacobian of "
                           "M q̈ - f at given accelerations.")
                doc = (f"(...,{n},{len(cols)}) ∂(M q̈ - f)_i/∂y_j, rows the equations of {', '.join(acc)}, columns y = "
                       f"{', '.join(cols)} (a coordinate's through the closure, ∂x/∂q = J⁻¹ B); the linearised "
                       f"motion is M δq̈ = -Σ_j ∂(M q̈ - f)/∂y_j δy_j")
                ins, unit = inputs + tuple(acc) + params, "N or N m (the row's) per unit of y_j"
            else:
                par = [p[i] * (p[j] if j < n else 1) for i in range(n) for j in range(n + 1)]
                summary = f"The equations of motion of one wheel system, {what.split(':')[0]}: [M | f] of M q̈ = f."
                doc = (f"(...,{n},{n + 1}) (M | f) of M q̈ = f, {what}, q̈ = ({accs}): M the mass matrix (by the "
                       f"coordinates' units), f the generalised forces (gravity, the spring and damper (66), the "
                       f"tyre's N = max(0, k_Tv Δ_v + c_Tv Δ̇_v), the gyroscopic and centripetal terms)")
                ins, unit = inputs + params, "kg, kg m, kg m^2 | N, N m"
            yield KernelSpec(name + ("_jacobian" if jacobian else ""), (34, 35, 36, 37, 38, 39, 66), summary, ins, out,
                             out.shape, unit, doc, _MOTION_NOTES, ("c", "i", "p_L", "q"), _MOTION_SAMPLE,
                             lets=lets,
                             parities=tuple("even" if v > 0 else "odd" for v in par)).check()


_MOTION_NOTES = {**_CLOSURE_NOTES, "theta_oa": "lower arm's angle (2) of the solved state",
                 "theta_bc": "upper arm's angle (3) of the solved state",
                 "alpha_K": "kingpin rotation angle of the solved state (left positive, like α)",
                 "l_I": "the tie rod's length at the design pose (its free length, compliant)",
                 "W_W": "weight of the wheel (the wheel system's only mass: the kingpin part and the arms massless)"}
# The closure's joint sample; the motion's own inputs over their domains
_MOTION_SAMPLE = _CLOSURE_SAMPLE


_LOADS = tuple(range(49, 63))


def _loads_specs():
    """The member loads (49)-(62): the solution, and the linear system it solves (for a state's rank)."""
    solution = kernel(loads.member_loads, *_LOADS, note="forces [N] on the kingpin part (X_L ... F_I), on the arms from "
                      "the body (X'_L ...), moments [N m]; F_I tension positive, F_S compression positive; then the two "
                      "pivots (0 where the system is singular: the forces are then NaN or meaningless)")
    A, _ = loads.linear_system()
    yield replace(solution, solves=A)
    yield replace(solution, name="loads_system", returns=(), solves=None, summary="The linear system of (49)-(62) in the member forces at a "
                  "state: [A | rhs], one row per balance.", expr=loads.loads_system(), out_shape=(15, 16),
                  out_unit="1, m | N, N m", out_doc="(...,15,16) rows: the balances (49)-(62) and the lower arm's "
                  "moment about y_L; columns: the coefficients of X_L, Y_L, Z_L, X_U, Y_U, F_I, X'_L, Y'_L, Z'_L, M'_L, "
                  "M'_Ly, X'_U, Y'_U, M_U, F_S, then the right-hand side").check()


# Kernels that are no model function's and whose output has no row of the symbol table: internals of another
# kernel, each with what checks it instead.
INTERNAL = {"loads_system": "the linear system member_loads solves, [A | rhs] of (49)-(62): its entries are "
                            "compared at 30 digits like every kernel's; the mirror rule on member_loads' solution "
                            "(tests/test_mirror.py), and tests/test_loads.py solves it state by state"}

def _registered_specs():
    """The kernels the model functions register (``kernel=`` of ``derive.model.equation``), in the order of the
    equation that registers each; it cites that equation, then the function's other registered equations in
    number order, or ``cites``: those and any other equation it implements, in the order given."""
    regs = registered()
    for r in regs.values():
        if r.kernel is None:
            continue
        options = dict(r.kernel)
        own = tuple(n for n, o in regs.items() if o.model is r.model and n != r.number)
        # the equations it cites, in this order: by default the registering one, then the function's others
        cites = tuple(options.pop("cites", (r.number, *own)))
        if not {r.number, *own} <= set(cites) or len(set(cites)) != len(cites):
            raise ValueError(f"kernel {r.model.__name__} of ({r.number}): cites={cites} must name ({r.number}) and "
                             f"the function's other registered equations {own} (and may name others), each once")
        yield kernel(r.model, *cites, **options)


def _unique(specs):
    names = [s.name for s in specs]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ValueError(f"kernels registered twice: {twice}")
    return specs


# The model functions' kernels (registered with their equations), then the member loads' (49)-(62)
# (derive/model/loads.py) and the closure's (derive/model/closure.py), which are no one equation's.
SPECS = _unique(tuple(_registered_specs()) + tuple(_loads_specs()) + tuple(_closure_specs()) + tuple(_motion_specs()))


@dataclass(frozen=True)
class SolverSpec:
    """Newton's method as a kernel: two kernels of one family (the same argument list) iterated sample by
    sample inside the generated loop.  ``step`` gives the Newton step of the unknowns, its first n_unknowns
    inputs (the starts); ``check`` gives the residuals (its first n_unknowns outputs) and what else a stopped
    sample reports.  Each sample iterates on its own: after a step it is checked if the step is not finite (a
    singular Jacobian: its finite components are still taken) or no component exceeds ``step_small``, and it
    stops if the step was not finite or every residual is within ``tolerance``; at ``iterations`` steps (at
    most 10^4; NaN: none) it stops anyway, the last iterate checked.  The result per sample: the iterate, the
    check of it, and 1 where it stopped on a step that was not finite (else 0).  Its arithmetic is the two
    kernels': in the strict build the result is theirs to the bit, whatever else is in the call."""

    name: str
    summary: str
    step: KernelSpec
    check: KernelSpec

    STOPS = ("tolerance", "step_small", "iterations")
    _STOP_DOCS = {"tolerance": "every residual within this stops a sample [the residuals' unit]",
                  "step_small": "a sample is checked once no component of its step exceeds this [the unknowns' unit]",
                  "iterations": "the most steps a sample takes (a whole number, at most 10^4; NaN: none) [1]"}
    # names the generated C solver uses for itself: no input may take one (nor begin with fw_ or g_)
    _LOCALS = ("n", "m", "j", "i0", "out")
    equations = property(lambda self: self.step.equations)
    points = property(lambda self: self.step.points)
    has_side = property(lambda self: self.step.has_side)
    out_unit = property(lambda self: f"{self.step.out_unit}; {self.check.out_unit}; 1")
    solves = None

    def __post_init__(self):
        if self.step.inputs != self.check.inputs or self.step.out_shape != (self.n_unknowns,):
            raise ValueError(f"solver {self.name}: its step and check kernels must share one argument list, and the "
                             "step be a vector of the unknowns")
        if any(self.step.width(n) != 1 for n in self.unknowns) or self.check.n_out < self.n_unknowns:
            raise ValueError(f"solver {self.name}: the unknowns must be scalars, each with its residual in the check")
        clash = [n for n in self.step.inputs if n in self.STOPS + self._LOCALS or n.startswith(("fw_", "g_"))]
        if clash:
            raise ValueError(f"solver {self.name}: inputs named as the solver's own arguments or locals: {clash}")

    @property
    def n_unknowns(self) -> int:
        return self.step.n_out

    @property
    def unknowns(self) -> tuple[str, ...]:
        return self.step.inputs[:self.n_unknowns]

    @property
    def inputs(self) -> tuple[str, ...]:
        return self.step.inputs + self.STOPS

    @property
    def out_shape(self) -> tuple[int, ...]:
        return (self.n_out,)

    @property
    def n_out(self) -> int:
        return self.n_unknowns + self.check.n_out + 1

    def width(self, name: str) -> int:
        return 1 if name in self.STOPS else self.step.width(name)

    def input_doc(self, name: str) -> str:
        if name in self.STOPS:
            return f"{name}: {self._STOP_DOCS[name]}"
        doc = self.step.input_doc(name)
        return doc.replace(" of the current iterate", ", the start") if name in self.unknowns else doc

    @property
    def out_doc(self) -> str:
        k = self.n_unknowns
        return (f"(...,{self.n_out}) the last iterate of {', '.join(self.unknowns)} [{self.step.out_unit}]; then "
                f"{self.check.name} of it ({self.check.out_doc.split(') ', 1)[1]}); then 1 where the sample stopped "
                f"on a step that was not finite (a singular Jacobian), else 0.  A sample converged where each of "
                f"outputs {k}..{2 * k - 1} (its residuals) is within the tolerance")


SOLVERS = tuple(SolverSpec(f"closure_newton_{mode}", f"Linkage closure, travel given as {what}: Newton's method from "
                           "each state's start, state by state, to the tolerance (the closure's solver).",
                           *(next(s for s in SPECS if s.name == f"closure_{kind}_{mode}") for kind in ("step", "check")))
                for mode, what in (("wheel", "the wheel centre's height"), ("ball", "the lower ball joint's height")))


def implementing(number: int) -> tuple[str, ...]:
    """The kernels and solvers that implement equation ``number``: every spec that cites it, in the order they
    are emitted (the registry's list, the audit's, and the docstrings' citations all come from here)."""
    return tuple(k.name for k in SPECS + SOLVERS if number in k.equations)
