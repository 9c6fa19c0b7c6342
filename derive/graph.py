"""The front wheel system as a whole: Fig. 22 of the paper, from the model's own dependency graph.

§5 of Irie & Ueda (1967) draws the front wheel system as an input-output block diagram (Fig. 22) and
describes it in lines 827, 829 and 831 of irie-ueda-1967.txt: steering changes, in the steering
mechanism [S], [K], [R], the ground steer angle, the ground camber and the kingpin rotation angle,
which bear on the tyre's deformation and on the motion; the tyre deformation mechanism [T], [R_c] gives
the deformations, the speed conditions [B], [Q], [V] the slip angle, spin rate and speed, [M_a], [M_p]
the gyroscopic moments; the contact-point formulas [E'], [E''], [E'''], [E*] give the points of action
of the forces, [L_s], [A], [F_s] the spring force; these deformations, forces and moments meet in the
links' equations of motion, which determine the front wheel system's motion and pass the links' forces
and constraint moments through the two arms' axes to the body and on to the rear wheel system; the
body's motion is fed back as speed and slip angle, or as translation and rotation.  This module rebuilds
that diagram from what each audited equation consumes and produces, not by hand; ``generated/FIG22.md``
(template FIG22.md.j2) draws it as a Mermaid flowchart.

What is data here, stated once: ``BLOCKS``, the paper's block labels, with the reason and §5's words
for each (the equations each groups name it where they are registered, ``block=`` of
``derive.model.equation``); ``STATED``, every relation §5 states, in its words, with its
line; ``INLINE``, a relation of the model that no signature shows; ``ALIASES``, one quantity under two
names; ``EXTERNAL``, what the inputs that no equation produces are (steering, body motion, road, the
links' own motion, vehicle data); ``OUTSIDE``, Fig. 22's nodes beyond the front wheel system.
Everything else comes from the audit's records and the model:

* An equation consumes its model function's inputs (``derive.model.symbolic``: the signature every
  derivation's forms are built from, so its forms' free symbols; points as their three coordinates;
  the side sign u is no quantity) and produces the function's outputs, plus every symbol one of its
  forms is named after (the audit's convention: a form named after a symbol defines it, e.g. H_α's
  components in (42)), except forms that are components of a vector (x, y, z; λ, μ, ν) and names the
  function takes as inputs (the terms N, S_C of (37)-(39)).  The signature, not the forms, is read
  because building the derivations costs seconds and the graph must cost well under one; an equation
  whose model function has no signature falls back to its derivation's forms (``_from_forms``).  The
  link equations (49)-(62) are balances of free bodies whose model functions take any frames and points:
  each is read as the loads' solution reads it (``derive.model.loads.interface``): it determines the
  unknowns of its block of the block-triangular system and takes the state and the earlier blocks'.
  The solution's rows that no paper equation numbers (the lower arm's moment about y_L) belong to the
  block of their free body (the numbered row before them): their unknowns (M'_Ly) are its products.
* A model function may build another block's product inside itself, from that block's own inputs,
  instead of taking it as an input: the moments of (37)-(39) are taken about K at the points of action
  of (31)-(33), which ``derive.model.motion.arms`` builds less K.  Such a relation is the model's, but
  no signature shows it: ``INLINE`` names it, and tests/test_graph.py checks that the model builds
  those very points.  It is a dependency like the others.
* A block produces what its equations produce and consumes what they consume that it does not
  produce itself; an edge A -> B carries every quantity A produces and B consumes.
* The graph is the instantaneous one.  The state of the front wheel system (the links' positions and
  velocities, the accelerations the equations of motion balance) and the body's motion are given at an
  instant: the input nodes "link motion" and "body motion".  The motion the links' equations of motion
  determine (frontwheel.motion builds them, an ODE solver integrates them; not part of the instant) and
  the body's motion fed back from the loads it receives (no equations of motion of the body) are
  relations §5 states that the instantaneous model does not compute: drawn dotted, in their own
  colour, and no dependency.  The cycles that remain are the
  algebraic couplings of one instant.
* What §5 states (``STATED``): each relation is either the model's, a path of drawn dependencies from
  each of its sources to each of its destinations (a group, such as "the equations of motion", standing
  for any of its blocks), or declared not computed, with the reason, and drawn as such.  ``build``
  refuses a stated relation that is neither, and a declaration "not computed" where the model has a path.
* Balance equations' unknowns.  A balance equation is drawn as producing what its model function
  solves it for and consuming everything else it contains.  Where two blocks produce one quantity
  (an unknown that a balance equation and a law both determine, such as the spring force F_S of the
  arms' balance and of the spring law (66)), the two determine it together: each is drawn as also
  consuming it from the other, a two-way edge, and the pair is one strongly connected component.
  The same holds inside a block (M_α by (41) and (42)), where it is no edge.
* The forces and moments (unit N, N m) an equation-of-motion block produces and no other block
  consumes are the loads it passes on: a free body's reaction that no other member of the model takes
  is applied by what holds that body, which for the arms is the body of the car, at their axes (§5,
  line 831).  They go to the body node.  Other products that no block consumes (the frames' matrices,
  the wheel's rotation angles (40)) are listed, not drawn.

``cycles()`` returns the strongly connected components of more than one block; tests/test_graph.py
asserts they are exactly the paper's couplings.
"""
from __future__ import annotations

import importlib
import pkgutil
import re
import unicodedata
from dataclasses import dataclass, field

from derive.symbols import BY_NAME, POINTS


@dataclass(frozen=True)
class Text:
    """Words of the paper as the OCR has them, and the lines of irie-ueda-1967.txt (1-based) they stand
    on: ``quote`` is a substring of those lines joined (a phrase the text breaks across two lines)."""
    lines: tuple[int, ...]
    quote: str

    @property
    def where(self) -> str:
        return ", ".join(str(n) for n in self.lines)


# §5's three lines (827, 829, 831): the words each block and relation below quotes.
_STEERING = Text((827,), "まず操舵により、操舵機構 [S], [K], [R] において対地舵角、対地キャンバ角、キングピン回転角が変化し")
_TO_TYRE_AND_MOTION = Text((827,), "それがタイヤ変形、自動車全系の運動に関連する")
_TYRE = Text((827,), "タイヤ変形機構 [T], [R_c] によりタイヤ変形量が")
_SPEED = Text((827,), "車速条件 [B], [Q], [V] により前輪横すべり角、前輪回転角速度、前車輪速度がきまり")
_GYRO = Text((827,), "[M_a], [M_p] によりジャイロモーメントが求められる")
_POINTS = Text((829,), "タイヤ接地点計算式 [E'], [E''], [E'''], [E*] により力の作用点が決定し")
_SPRING = Text((829,), "[L_s], [A], [F_s] により懸架ばね力が決まる")
_MOTION = Text((829, 831), "これらの変形、力、モーメントが各リンク機構に関する一連の運動方程式によって相互に関連し合い")
_DETERMINED = Text((831,), "前輪系の運動が決定する")
_TO_BODY = Text((831,), "リンク機構からの力、拘束モーメントは2つのアーム回転軸を通して車体、さらに後輪系に伝達される")
_FED_BACK = Text((831,), "車体運動は車速と横すべり角、あるいは並進、回転運動として前輪系に帰還される")


@dataclass(frozen=True)
class Block:
    id: str  # Mermaid node id
    labels: tuple[str, ...]  # Fig. 22's labels for it ("" where §5 names none)
    title: str
    equations: tuple[int, ...]
    reason: str  # why these equations are this block of Fig. 22
    motion: bool = False  # the links' equations of motion: their unconsumed loads are passed on
    text: Text | None = None  # §5's words for it (None: a block of the model §5 names none for)


def _placed() -> dict:
    """{block id: the equations registered to it (``block=`` of derive.model.equation), in number order}."""
    from derive.model import registered

    out = {}
    for r in registered().values():
        out.setdefault(r.block, []).append(r.number)
    return {k: tuple(v) for k, v in out.items()}


_PLACED = _placed()


def block(id, labels, title, reason, **kw) -> Block:
    """A block of Fig. 22 with the equations the model registers to it."""
    return Block(id, labels, title, _PLACED.get(id, ()), reason, **kw)


# Fig. 22's blocks (§5, lines 827-831 of irie-ueda-1967.txt); each equation names its block where it is
# registered (derive.model.equation), so is in exactly one.
BLOCKS: tuple[Block, ...] = (
    block("frames", (), "coordinate frames",
          "§2's transformations, the language every block is written in; Fig. 22 draws no block for them"),
    block("S", ("[S]",), "ground steer angle", "§5: the steering mechanism [S] gives the ground steer angle",
          text=_STEERING),
    block("K", ("[K]",), "ground camber", "§5: the steering mechanism [K] gives the ground camber",
          text=_STEERING),
    block("R", ("[R]",), "kingpin rotation angle",
          "§5: the steering mechanism [R] gives the kingpin rotation angle; the spindle about the kingpin (10) and "
          "the tie rod H→I (18), the link through which steering turns the kingpin, are that mechanism",
          text=_STEERING),
    block("V", ("[V]",), "front wheel speed",
          "§5: the speed condition [V], the front wheel's speed: the contact centre's velocity, its direction (12) "
          "and magnitude (14)", text=_SPEED),
    block("B", ("[B]",), "front slip angle", "§5: the speed condition [B], the front slip angle", text=_SPEED),
    block("Q", ("[Q]",), "wheel spin rate", "§5: the speed condition [Q], the wheel's spin rate", text=_SPEED),
    block("tyre_forces", (), "road forces on the tyre",
          "the four forces of §4.1 and their laws (§4.5), which §5's text names no block for: they enter Fig. 22's "
          "tyre deformation and equations of motion"),
    block("T", ("[T]",), "tyre deformation", "§5: the tyre deformation mechanism [T], the deformations",
          text=_TYRE),
    block("R_c", ("[R_c]",), "effective radius",
          "§5: the tyre deformation mechanism [R_c], the effective radius r_e (r_c is the OCR's r_e)", text=_TYRE),
    block("E1", ("[E']",), "contact centre", "§5: the contact-point formula [E'], the deformed contact centre",
          text=_POINTS),
    block("E2", ("[E'']", "[E''']", "[E*]"), "points of action",
          "§5: the contact-point formulas [E''], [E'''], [E*], where N, C and R, S_C act; one model function "
          "computes the three, so they are one block", text=_POINTS),
    block("road_plane", (), "body roll from the road",
          "the relation of §4.5 between the body's roll and both contact centres on a flat road, through which "
          "Fig. 22's body motion meets the road"),
    block("M_a", ("[M_a]",), "steering gyroscopic moment", "§5: the gyroscopic moment [M_a]", text=_GYRO),
    block("M_p", ("[M_p]",), "roll gyroscopic moment",
          "§5: the gyroscopic moment [M_p] (M_ψ; p the OCR's ψ)", text=_GYRO),
    block("A", ("[A]",), "arms' angles and spring seat",
          "§5: [A], the arms, between the links' motion and the spring length: their angles and the seat P on OA",
          text=_SPRING),
    block("L_s", ("[L_s]",), "spring length", "§5: [L_s], the spring's direction, length and deflection",
          text=_SPRING),
    block("F_s", ("[F_s]",), "spring force", "§5: [F_s], the suspension spring's force", text=_SPRING),
    block("wheel", ("equations of motion",), "wheel",
          "§5: the links' equations of motion, the wheel's: its translation (34)-(36), rotation (37)-(39) and "
          "the rotation angles they balance (40)", motion=True, text=_MOTION),
    block("kingpin", ("equations of motion",), "kingpin part",
          "§5: the links' equations of motion, the kingpin part's (§4.3)", motion=True, text=_MOTION),
    block("arms", ("equations of motion",), "arms",
          "§5: the links' equations of motion, the arms' (§4.4), whose axes pass the loads to the body", motion=True,
          text=_MOTION),
)



def check_placed(placed, blocks=BLOCKS):
    """Every block an equation is registered to (``placed``: {block id: equations}) is one of ``blocks``."""
    unknown = {k: v for k, v in sorted(placed.items()) if k not in {b.id for b in blocks}}
    if unknown:
        raise ValueError(f"equations registered to blocks derive.graph.BLOCKS does not have: {unknown}")


check_placed(_PLACED)

# One quantity under two names: {name: (the name it is drawn as, why)}.
ALIASES = {
    **{f"{c}_e_p_r": (f"{c}_e_p", "E' in the wheel frame: the point of (30) carried by (4)") for c in "xyz"},
    **{f"{c}_e_p_{s}": (f"{c}_e_p", f"E' of {s} side's wheel (67): each side's [E'] block, the two front wheel "
                                    "systems being the one diagram mirrored") for c in "xyz" for s in ("this", "other")},
}

# Forms named after a symbol that are a vector's components, not that symbol's definition.
COMPONENT_FORMS = ("x", "y", "z", "lambda", "mu", "nu")

# Relations of the model that no signature shows: {(src block, dst block): (names, why)}: dst's model function
# builds src's products ``names`` inside itself, from src's own inputs (tests/test_graph.py checks each).
INLINE = {
    ("E2", "wheel"): (
        ("x_e2_r", "y_e2_r", "z_e2_r", "x_e3_r", "y_e3_r", "z_e3_r", "x_estar_r", "y_estar_r", "z_estar_r"),
        "(37)-(39) take the moments of N, of C and R, and of S_C about K at their points of action: "
        "derive.model.motion.arms builds E'' - K, E''' - K, E* - K from the d'', d''', d* and road directions "
        "of (31)-(33), with E' - K = (0, Δ_u, -r_e) in the wheel frame"),
}


@dataclass(frozen=True)
class External:
    id: str
    title: str
    names: tuple[str, ...]
    why: str
    drawn: bool = True


# What the quantities no equation produces are.  The first match wins; "data" takes the rest.
EXTERNAL: tuple[External, ...] = (
    External("steering", "steering", ("alpha", "alpha_K_dot", "x_i", "y_i", "z_i"),
             "§5 (827): the driver's input: the steer angle, its rate, and the inner tie-rod end the steering gear "
             "moves"),
    External("body_motion", "body motion (fed back)",
             ("V", "beta", "yaw_rate", "theta", "phi", "psi", "psi_dot", "rho"),
             "§5 (831): the body's motion fed back: speed, slip angle, yaw, pitch, roll and the turning radius, given "
             "at the instant (the body's equations of motion are not in the model)"),
    External("road", "road", ("N",), "the road's normal reaction on the tyre (flat road: (67))"),
    External("link_motion", "link motion (state)",
             ("sigma", "x_a", "y_a", "z_a", "x_b", "y_b", "z_b", "x_h", "y_h", "z_h", "x_e", "y_e", "z_e", "delta_dot",
              "x_k_r_dd", "y_k_r_dd", "z_k_r_dd", "phi_star_x_dd", "phi_star_z_dd"),
             "the front wheel system's own state at the instant: positions, rates and the accelerations its "
             "equations of motion balance, given (§5, 831: the equations of motion determine it; the model does "
             "not integrate them)"),
    External("data", "vehicle data", (), "constants of the car: geometry, stiffnesses, inertias, tyre and road "
             "coefficients (listed, not drawn: every block has some)", drawn=False),
)
OUTPUT_ID = "body"
LOAD_UNITS = ("N", "N m")  # a force or a moment: what an equation-of-motion block passes on as a load
OUTPUT_TITLE = "body (loads through both arms' axes)"


@dataclass(frozen=True)
class Outside:
    id: str
    title: str
    why: str


# Fig. 22's nodes beyond the front wheel system that the model has nothing of.
OUTSIDE: tuple[Outside, ...] = (
    Outside("rear", "rear wheel system", "§5 (831): the loads the body receives pass on to it; not in the model"),
)


def groups(blocks=BLOCKS) -> dict:
    """The groups a stated relation may name, each standing for any of its blocks: the links' equations of
    motion, the front wheel system."""
    return {"motion": tuple(b.id for b in blocks if b.motion), "front_wheel_system": tuple(b.id for b in blocks)}


@dataclass(frozen=True)
class Stated:
    """A relation §5 states: from each of ``src`` to each of ``dst`` (node ids, or names of ``groups()``)."""
    src: tuple[str, ...]
    dst: tuple[str, ...]
    says: str  # what the text says, in English
    text: Text
    not_computed: str = ""  # why the model does not compute it ("": a path of the model's dependencies has it)
    label: str = ""  # not computed: the drawn edge's label


# Every relation between Fig. 22's blocks and nodes that §5 states, in the order of its text.
STATED: tuple[Stated, ...] = (
    Stated(("steering",), ("S", "K", "R"), "steering changes the ground steer angle, ground camber and kingpin "
           "rotation angle in the steering mechanism [S], [K], [R]", _STEERING),
    Stated(("S", "K"), ("T",), "the ground steer angle and the ground camber bear on the tyre's deformation",
           _TO_TYRE_AND_MOTION),
    Stated(("R",), ("T",), "the kingpin rotation angle bears on the tyre's deformation", _TO_TYRE_AND_MOTION,
           not_computed="the kingpin's rotation α_K turns the wheel to its steer angle α, on which the tyre's "
           "deformation (27), (28) depends; the model's coordinate is α, taken from the steering, and (11) gives "
           "α_K from it: the model computes the relation the other way, and nothing of [R] reaches [T]",
           label="α_K sets α: (11) the other way"),
    Stated(("S", "K", "R"), ("motion",), "the three bear on the motion", _TO_TYRE_AND_MOTION),
    Stated(("L_s", "A"), ("F_s",), "[L_s], [A], [F_s] determine the spring force", _SPRING),
    Stated(("T", "R_c", "E1", "E2", "F_s", "M_a", "M_p"), ("motion",), "the deformations, the forces at their "
           "points of action and the spring force, and the gyroscopic moments meet in the links' equations of "
           "motion", _MOTION),
    Stated(("motion",), ("link_motion",), "the equations of motion determine the front wheel system's motion",
           _DETERMINED,
           not_computed="the instantaneous model evaluates (34)-(62) at a given state, solving them for the loads; "
           "the equations of motion made of them (frontwheel.motion: WheelSystem.rate, M q̈ = f in the wheel system's "
           "freedoms) and their linear model (WheelSystem.linearise, its modes) determine the motion, in time by an "
           "ODE solver on WheelSystem.rate (the project has no integrator of its own)",
           label="the motion: frontwheel.motion (WheelSystem.rate, linearise)"),
    Stated(("motion",), (OUTPUT_ID,), "the links' forces and constraint moments pass through the two arms' axes "
           "to the body", _TO_BODY),
    Stated((OUTPUT_ID,), ("rear",), "and on to the rear wheel system", _TO_BODY,
           not_computed="the rear wheel system is not in the model", label="to the rear wheel system"),
    Stated((OUTPUT_ID,), ("body_motion",), "the body's motion, from the loads it receives, is fed back to the "
           "front wheel system", _FED_BACK,
           not_computed="the body's equations of motion are not in the model: its motion is an input of the instant",
           label="fed back: speed and slip angle, or translation and rotation"),
    Stated(("body_motion",), ("V",), "as speed and slip angle (the body's V and β, which [V]'s (12), (14) take)",
           _FED_BACK),
    Stated(("body_motion",), ("front_wheel_system",), "or as translation and rotation", _FED_BACK),
)


@dataclass
class Graph:
    blocks: tuple[Block, ...]
    consumes: dict  # block id -> sorted names it takes from outside itself
    produces: dict  # block id -> sorted names
    edges: dict  # (src id, dst id) -> tuple of names; src/dst are block or external ids
    externals: dict  # external id -> sorted names
    outputs: tuple[str, ...]  # what the output node receives
    unconsumed: dict  # block id -> products no block consumes, not drawn
    anchors: dict  # equation number -> AUDIT.md anchor
    uncomputed: dict = field(default_factory=dict)  # (src, dst) -> label: stated by §5, not computed, no dependency
    records: dict = field(default_factory=dict)  # equation number -> title
    stated: tuple = ()  # (Stated, {(src, dst): the path of drawn dependencies, None where not computed})

    def dependency_edges(self):
        """The block -> block edges (the ones a cycle can run through), sorted."""
        ids = {b.id for b in self.blocks}
        return sorted(e for e in self.edges if e[0] in ids and e[1] in ids)


def github_anchor(heading: str) -> str:
    """GitHub's anchor of a Markdown heading (github-slugger): lower case, everything but letters,
    marks, digits, connector punctuation, '-' and ' ' removed, spaces as '-'."""
    keep = (ch for ch in heading.strip().lower()
            if ch in "- " or unicodedata.category(ch)[0] in "LMN" or unicodedata.category(ch) == "Pc")
    return "".join(keep).replace(" ", "-")


def section_heading(record) -> str:
    """The heading AUDIT.md.j2 gives an equation's section (kept in step with that template)."""
    return f"({record['number']}) {record['title']}: `{record['verdict']}`"


def _model_functions() -> dict:
    """{name: model function} over derive.model's modules (the ones with a signature interface)."""
    import derive.model as model

    found = {}
    for m in sorted(pkgutil.iter_modules(model.__path__), key=lambda m: m.name):
        mod = importlib.import_module(f"derive.model.{m.name}")
        for name, fn in sorted(vars(mod).items()):
            if callable(fn) and hasattr(fn, "inputs") and hasattr(fn, "outputs") and getattr(fn, "__module__", "") == mod.__name__:
                found.setdefault(name, fn)
    return found


def _coordinates(names, points=()):
    out = []
    for n in names:
        out += POINTS[n].components if (n in points or n not in BY_NAME) and n in POINTS else [n]
    return out


def _from_forms(number):
    """(consumed, produced) of equation ``number`` from its derivation's forms: slow (every derivation
    is built), for an equation whose model function has no signature interface.  Consumed: the forms'
    free symbols; produced: a relation's solved symbols, the ``quantity``, its kernels' ``returns``."""
    from derive.equations import derivations
    from derive.kernels import SPECS

    d = derivations()[number]
    free, solved = set(), set()
    for f in d.forms.values():
        if isinstance(f, dict):
            solved |= set(f)
            free |= set().union(*(v.free_symbols for v in f.values()))
        else:
            free |= f.free_symbols
    produced = {s.name for s in solved} | ({d.quantity} if d.quantity else set())
    produced |= {c for s in SPECS if s.name in d.kernels for c in _coordinates(s.returns)}
    return sorted({s.name for s in free} - produced), sorted(produced)


def equation_interface(record, functions) -> tuple[list, list]:
    """(consumed, produced) names of one audited equation, aliases applied, u left out."""
    fn = functions.get(record["name"])
    if fn is None and 49 <= record["number"] <= 62:  # the link equations: as the loads' solution reads them
        from derive.model import loads

        ins, produced = loads.interface(record["number"])
        consumed = _coordinates(ins, loads.member_loads.points)
    elif fn is None:
        consumed, produced = _from_forms(record["number"])
    else:
        consumed = _coordinates(fn.inputs, fn.points)
        produced = _coordinates(fn.outputs)
        produced += [f for f in record.get("derived_latex", {}) if f in BY_NAME and f not in COMPONENT_FORMS
                     and f not in fn.inputs]
    alias = lambda n: ALIASES.get(n, (n,))[0]  # noqa: E731
    return (sorted({alias(n) for n in consumed} - {"u"}), sorted({alias(n) for n in produced} - {"u"}))


def unnumbered_unknowns() -> dict:
    """{equation number: unknowns}: the loads' solution's rows that no paper equation numbers, each given to
    the numbered row before it (``loads.equations`` lists each free body's rows together: the lower arm's
    moment about y_L follows (59))."""
    from derive.model import loads

    out = {}
    for rows, names in loads.BLOCKS:
        for r in rows:
            if loads.ROW_EQUATIONS[r] is None:
                before = next(loads.ROW_EQUATIONS[j] for j in range(r, -1, -1) if loads.ROW_EQUATIONS[j] is not None)
                out.setdefault(before, []).extend(names)
    return {n: tuple(sorted(set(v))) for n, v in out.items()}


def check_blocks(records, blocks=BLOCKS):
    """Every audited equation in exactly one block, every block id valid and unique."""
    numbers = [r["number"] for r in records]
    owners = {}
    for b in blocks:
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", b.id):
            raise ValueError(f"block {b.id!r}: not a valid Mermaid id")
        for n in b.equations:
            owners.setdefault(n, []).append(b.id)
    bad = {n: owners.get(n, []) for n in numbers if len(owners.get(n, [])) != 1}
    if bad:
        raise ValueError(f"equations not in exactly one block of derive.graph.BLOCKS: {bad}")
    if len({b.id for b in blocks}) != len(blocks):
        raise ValueError("duplicate block ids")


def path(edges, src, dst) -> tuple[str, ...] | None:
    """The shortest path src -> ... -> dst along ``edges`` (pairs), the first in sorted order; None if none."""
    succ = {}
    for a, b in sorted(edges):
        succ.setdefault(a, []).append(b)
    before, frontier = {src: None}, [src]
    while frontier:
        nxt = []
        for v in frontier:
            for w in succ.get(v, ()):
                if w not in before:
                    before[w] = v
                    nxt.append(w)
        if dst in before:
            out = [dst]
            while before[out[-1]] is not None:
                out.append(before[out[-1]])
            return tuple(reversed(out))
        frontier = nxt
    return None


def stated_relations(edges, present, stated=STATED, blocks=BLOCKS) -> tuple[tuple, dict]:
    """(for each of ``stated``: (the relation, {(src, dst): its path or None})), the uncomputed edges) over the
    drawn dependencies ``edges``: each source to each destination a group standing for any of its blocks in
    ``present`` (a path to one suffices; not computed, it is drawn from and to each; a block not in ``present``
    has no audited equation yet, and a relation of it is left out).  Refuses a relation the
    model has no path for that is not declared not computed, and a declaration where it has one."""
    named, ids = groups(blocks), {b.id for b in blocks}

    def members(n):
        return tuple(b for b in named.get(n, (n,)) if b in present or b not in ids)

    out, uncomputed = [], {}
    for s in stated:
        pairs = {}
        for a in s.src:
            for b in s.dst:
                if not members(a) or not members(b):  # a block with no audited equation yet: nothing to draw
                    pairs[(a, b)] = None
                    continue
                found = [p for x in members(a) for y in members(b) if (p := path(edges, x, y))]
                pairs[(a, b)] = min(found, key=lambda p: (len(p), p)) if found else None
                if s.not_computed and found:
                    raise ValueError(f"§5 (line {s.text.where}) {a} -> {b}: declared not computed, but the model has "
                                     f"{' -> '.join(pairs[(a, b)])}")
                if not s.not_computed and not found:
                    raise ValueError(f"§5 (line {s.text.where}) states {a} -> {b} ({s.says}): no path of the model's "
                                     "dependencies has it, and it is not declared not computed")
                if s.not_computed:
                    for x in members(a):
                        for y in members(b):
                            uncomputed[(x, y)] = s.label
        out.append((s, pairs))
    return tuple(out), dict(sorted(uncomputed.items()))


def build(records, blocks=BLOCKS, stated=STATED) -> Graph:
    """The block graph of the audited equations ``records`` (the audit's records, in order)."""
    check_blocks(records, blocks)
    functions = _model_functions()
    present = {r["number"]: r for r in records}
    owner = {n: b.id for b in blocks for n in b.equations if n in present}
    cons, prod = {b.id: set() for b in blocks}, {b.id: set() for b in blocks}
    extra = unnumbered_unknowns()
    for r in records:
        c, p = equation_interface(r, functions)
        cons[owner[r["number"]]] |= set(c)
        prod[owner[r["number"]]] |= set(p) | set(extra.get(r["number"], ()))
    for (src, dst), (names, _) in INLINE.items():
        if src in cons and dst in cons and prod[src] and prod[dst]:
            if not set(names) <= prod[src]:
                raise ValueError(f"INLINE {src} -> {dst}: {sorted(set(names) - prod[src])} are not {src}'s products")
            cons[dst] |= set(names)
    consumed_by = {}  # name -> the blocks that consume it, inside themselves too
    for b in blocks:
        for n in cons[b.id]:
            consumed_by.setdefault(n, set()).add(b.id)
    for b in blocks:
        cons[b.id] -= prod[b.id]
    producers = {}
    for b in blocks:
        for n in prod[b.id]:
            producers.setdefault(n, []).append(b.id)
    edges = {}
    for b in blocks:
        for n in cons[b.id]:
            for src in producers.get(n, []):
                edges.setdefault((src, b.id), set()).add(n)
    for n, who in producers.items():  # one quantity, several producers: they determine it together
        for a in who:
            for b2 in who:
                if a != b2:
                    edges.setdefault((a, b2), set()).add(n)
    external_of = {n: e.id for e in reversed(EXTERNAL) for n in e.names}
    externals = {e.id: set() for e in EXTERNAL}
    for b in blocks:
        for n in sorted(cons[b.id] - set(producers)):
            x = external_of.get(n, "data")
            externals[x].add(n)
            if next(e for e in EXTERNAL if e.id == x).drawn:
                edges.setdefault((x, b.id), set()).add(n)
    outputs, unconsumed = set(), {}
    for b in blocks:
        shared = {n for n, w in producers.items() if len(w) > 1}
        left = {n for n in prod[b.id] - shared if not consumed_by.get(n, set()) - {b.id}}  # no other block takes it
        loads = {n for n in left if BY_NAME[n].unit in LOAD_UNITS} if b.motion else set()
        outputs |= loads
        if loads:
            edges.setdefault((b.id, OUTPUT_ID), set()).update(loads)
        rest = {n for n in left - loads if n not in consumed_by}
        if rest:
            unconsumed[b.id] = tuple(sorted(rest))
    edges = {k: tuple(sorted(v)) for k, v in sorted(edges.items())}
    with_equations = {b.id for b in blocks if prod[b.id] or cons[b.id]}
    relations, uncomputed = stated_relations(edges, with_equations, stated, blocks)
    anchors = {r["number"]: github_anchor(section_heading(r)) for r in records}
    return Graph(tuple(blocks), {k: tuple(sorted(v)) for k, v in cons.items()},
                 {k: tuple(sorted(v)) for k, v in prod.items()}, edges,
                 {k: tuple(sorted(v)) for k, v in externals.items()}, tuple(sorted(outputs)), unconsumed, anchors,
                 uncomputed, {r["number"]: r["title"] for r in records}, relations)


def strongly_connected(nodes, edges) -> list[tuple[str, ...]]:
    """Tarjan's strongly connected components of the directed graph (nodes, edges), each sorted, in
    sorted order; deterministic."""
    succ = {n: sorted({b for a, b in edges if a == n}) for n in nodes}
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in succ[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(tuple(sorted(comp)))

    for n in sorted(nodes):
        if n not in index:
            visit(n)
    return sorted(out)


def cycles(graph: Graph, extra_edges=()) -> list[tuple[str, ...]]:
    """The strongly connected components of more than one block (the loops of one instant), with
    ``extra_edges`` (src, dst) added (a test's deliberate back-edge)."""
    ids = [b.id for b in graph.blocks]
    edges = set(graph.dependency_edges()) | set(extra_edges)
    return [c for c in strongly_connected(ids, edges) if len(c) > 1]


# --- what the template draws ------------------------------------------------------------------

# Points the symbol table has as three coordinates but no ``POINTS`` entry: {the paper's name: coordinates}.
NAMED_POINTS = {name: tuple(f"{c}_{p}_r" for c in "xyz")
                for name, p in (("E''", "e2"), ("E'''", "e3"), ("E*", "estar"))}


def short(names) -> str:
    """Names on an edge, concisely: a point's three coordinates as the point (E' for x_e_p, y_e_p, z_e_p)."""
    names, out = set(names), []
    points = [(p.upper().replace("_P", "'"), pt.components) for p, pt in sorted(POINTS.items())]  # as the paper: A, E'
    for p, components in points + sorted(NAMED_POINTS.items()):
        if set(components) <= names:
            names -= set(components)
            out.append(p)
    return ", ".join(sorted(out + sorted(names)))


def context(records) -> dict:
    """The FIG22.md.j2 template's context."""
    g = build(records)
    present = set(g.records)
    titles = {b.id: b.title for b in g.blocks} | {e.id: e.title for e in EXTERNAL} | {o.id: o.title for o in OUTSIDE}
    titles |= {OUTPUT_ID: "body", "motion": "the equations of motion", "front_wheel_system": "the front wheel system"}
    blocks = []
    for b in g.blocks:
        eqs = tuple(n for n in b.equations if n in present)
        label = " ".join(b.labels) if b.labels and b.labels[0].startswith("[") else ""
        span = ", ".join(f"({n})" for n in eqs) or "(not yet audited)"
        blocks.append({"id": b.id, "label": (label + " " if label else "") + b.title, "equations": eqs, "span": span,
                       "labels": b.labels, "reason": b.reason, "present": bool(eqs),
                       "text": {"where": b.text.where, "quote": b.text.quote} if b.text else None,
                       "links": [{"number": n, "anchor": g.anchors[n], "title": g.records[n]} for n in eqs],
                       "consumes": short(g.consumes[b.id]), "produces": short(g.produces[b.id]),
                       "unconsumed": short(g.unconsumed.get(b.id, ()))})
    externals = [{"id": e.id, "title": e.title, "why": e.why, "drawn": e.drawn, "names": short(g.externals[e.id])}
                 for e in EXTERNAL if g.externals[e.id] or e.id == "link_motion"]
    edges = [{"src": a, "dst": b, "label": short(ns)} for (a, b), ns in g.edges.items()]
    uncomputed = [{"src": a, "dst": b, "label": label} for (a, b), label in g.uncomputed.items()]
    arrow = lambda p: " → ".join(f"`{n}`" for n in p)  # noqa: E731
    stated = []
    for s, pairs in g.stated:
        how = [f"{arrow(p)}" for p in pairs.values() if p]
        stated.append({"says": s.says, "where": s.text.where, "quote": s.text.quote,
                       "relation": " → ".join(", ".join(titles[n] for n in side) for side in (s.src, s.dst)),
                       "computed": not s.not_computed, "how": "; ".join(how), "why": s.not_computed})
    return {"graph_blocks": blocks, "graph_externals": externals, "graph_edges": edges,
            "graph_uncomputed": uncomputed, "graph_uncomputed_from": len(edges),
            "graph_output": {"id": OUTPUT_ID, "title": OUTPUT_TITLE, "names": short(g.outputs)},
            "graph_outside": [{"id": o.id, "title": o.title, "why": o.why} for o in OUTSIDE],
            "graph_stated": stated,
            "graph_cycles": [{"blocks": c} for c in cycles(g)],
            "graph_aliases": [{"name": k, "as": v, "why": w} for k, (v, w) in sorted(ALIASES.items())],
            "graph_inline": [{"src": a, "dst": b, "names": short(ns), "why": w} for (a, b), (ns, w) in INLINE.items()]}
