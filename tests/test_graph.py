"""Fig. 22 from the model's dependency graph (derive/graph.py, generated/FIG22.md): every audited
equation in one block, exactly the paper's loops, every relation §5's text states drawn (computed where the
model computes it, marked where it does not), a well-formed Mermaid diagram, links that resolve."""
import dataclasses
import re
import time

import pytest
import sympy

from derive import emit, graph
from derive.model import loads, motion, wheel
from derive.symbols import sym

FIG22 = emit.GENERATED / "FIG22.md"
AUDIT = emit.GENERATED / "AUDIT.md"

# The strongly connected components the paper's coupling implies: {name: (blocks, why, blocks that must
# hold audited equations for it to exist)}.
PAPERS_LOOPS = {
    "tyre": (("B", "E1", "K", "S", "T", "V", "road_plane", "tyre_forces"),
             "The road forces deform the tyre (27), (28); the deformation moves the contact centre E' (30); E' "
             "sets the body's roll on the road (67), hence the ground steer angle and camber (8), (9), and the "
             "contact centre's direction of travel (12); these give the slip angle (15) and the camber thrust's "
             "camber, hence the road forces (63)-(65) again: §4.5's closing remark (the points of action and the "
             "forces depend on the tyre's deformation) and §5's 'these deformations, forces and moments are "
             "related to one another'.",
             ("tyre_forces", "T", "E1", "road_plane")),
    "spring": (("F_s", "arms"),
               "The spring force F_S is an unknown of the lower arm's balance (§4.4) that the spring law (66) also "
               "gives: the two determine it together ([L_s], [A], [F_s] -> the links' equations of motion).",
               ("arms", "F_s")),
}


@pytest.fixture(scope="module")
def fig(audit_records):
    return graph.build(audit_records)


def expected_loops(g):
    audited = {b.id for b in g.blocks if any(n in g.records for n in b.equations)}
    return sorted(blocks for blocks, _, needs in PAPERS_LOOPS.values() if set(needs) <= audited)


def assert_papers_loops(g, extra_edges=()):
    assert graph.cycles(g, extra_edges) == expected_loops(g), "a loop the paper's coupling does not imply (or one missing)"


def test_every_audited_equation_is_in_exactly_one_block(audit_records):
    for r in audit_records:
        owners = [b.id for b in graph.BLOCKS if r["number"] in b.equations]
        assert len(owners) == 1, f"({r['number']}) is in {owners}"
    numbers = [n for b in graph.BLOCKS for n in b.equations]
    assert len(numbers) == len(set(numbers)) and set(numbers) <= set(range(1, 68))
    # the link equations, still being added, are named already
    by_id = {b.id: b for b in graph.BLOCKS}
    assert by_id["kingpin"].equations == tuple(range(49, 55)) and by_id["arms"].equations == tuple(range(55, 63))
    assert all(b.reason for b in graph.BLOCKS)
    # a mapping that leaves one out, or names one twice, is refused
    short = tuple(dataclasses.replace(b, equations=b.equations[1:]) if b.id == "S" else b for b in graph.BLOCKS)
    with pytest.raises(ValueError, match=r"\b8\b"):
        graph.check_blocks(audit_records, short)
    twice = graph.BLOCKS + (graph.Block("extra", (), "again", (8,), "test"),)
    with pytest.raises(ValueError, match=r"\b8\b"):
        graph.check_blocks(audit_records, twice)


def test_the_loops_are_exactly_the_papers_couplings(fig):
    assert_papers_loops(fig)
    assert expected_loops(fig), "the tyre's loop is there with (63)-(67)"


def test_a_back_edge_is_caught(fig):
    """The spring force fed back into the arms' angles (their angles are the state, not the spring's
    product): a loop A -> L_s -> F_s -> A the paper does not have."""
    back = ("F_s", "A")
    assert back not in fig.dependency_edges()
    with pytest.raises(AssertionError, match="a loop the paper"):
        assert_papers_loops(fig, [back])
    assert any({"A", "F_s", "L_s"} <= set(c) for c in graph.cycles(fig, [back]))
    # and on a copy of the graph itself
    copy = dataclasses.replace(fig, edges={**fig.edges, back: ("F_S",)})
    with pytest.raises(AssertionError):
        assert_papers_loops(copy)


def test_two_producers_of_one_unknown_are_one_component(audit_records):
    """The rule for a balance equation's unknown that a law also gives: both produce it, and are drawn as
    determining it together (an edge both ways).  A stand-in balance producing F_S, as the spring law does."""
    balance = {"number": 999, "name": "spring_force", "title": "stand-in balance", "verdict": "definition"}
    blocks = graph.BLOCKS + (graph.Block("balance", (), "stand-in", (999,), "test", motion=True),)
    g = graph.build([*audit_records, balance], blocks)
    assert g.edges[("F_s", "balance")] == g.edges[("balance", "F_s")] == ("F_S",)
    assert any({"F_s", "balance"} <= set(c) for c in graph.cycles(g))
    assert "F_S" not in g.outputs


def test_strongly_connected_components():
    nodes = "abcde"
    edges = {("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"), ("d", "e"), ("e", "d")}
    assert graph.strongly_connected(nodes, edges) == [("a", "b", "c"), ("d", "e")]
    assert graph.strongly_connected(nodes, set()) == [(n,) for n in nodes]


def test_the_graph_is_fast_and_reads_the_signatures(audit_records, monkeypatch):
    graph.context(audit_records)  # warm: the model's modules imported
    start = time.perf_counter()
    graph.context(audit_records)
    assert time.perf_counter() - start < 1.0
    slow = []
    monkeypatch.setattr(graph, "_from_forms", lambda number: slow.append(number) or ([], []))
    graph.context(audit_records)
    assert not slow, f"equations without a model function's signature fall back to the slow forms: {slow}"


def test_the_forms_agree_with_the_signatures_where_both_read(audit_records):
    functions = graph._model_functions()
    for r in audit_records:
        if r["number"] in (8, 13, 15, 20, 21, 63, 66):
            assert graph.equation_interface(r, {}) == graph.equation_interface(r, functions), r["number"]


def test_inputs_and_outputs_are_nodes(fig):
    assert "psi" not in fig.externals["body_motion"], "(67) gives the roll: the body's roll is produced, not an input"
    assert fig.externals["steering"] and fig.externals["body_motion"] and fig.externals["road"]
    assert fig.outputs and all(n in ("X_r", "Y_r", "Z_r", "M_Wx_r", "M_Wz_r") or not n.startswith("phi_star")
                               for n in fig.outputs)


# --- §5's text (lines 827, 829, 831 of irie-ueda-1967.txt) ----------------------------------------

LOWER_AXIS = {"X_L_p", "Y_L_p", "Z_L_p", "M_L_p", "M_Ly_p"}  # the body's force and moments on the lower arm
UPPER_AXIS = {"X_U_p", "Y_U_p", "M_U"}  # on the upper arm


def test_the_loads_pass_through_both_arms_axes_to_the_body(fig):
    """§5 (831): the links' forces and constraint moments pass through the two arms' axes to the body: the
    body's reactions on the lower arm at its axis (X'_L, Y'_L, Z'_L, M'_L, and the project's M'_Ly) and on the
    upper arm (X'_U, Y'_U, M_U), which the arms' balances solve for and no other member takes."""
    assert set(fig.outputs) == LOWER_AXIS | UPPER_AXIS
    assert LOWER_AXIS | UPPER_AXIS <= set(loads.UNKNOWNS)
    assert "M_Ly_p" not in fig.externals["data"], "the lower arm's moment about y_L is solved for, not vehicle data"
    arrow, label = mermaid_edges()[("arms", "body")]
    assert arrow == "-->" and set(label.split(", ")) == LOWER_AXIS | UPPER_AXIS


def test_the_points_of_action_enter_the_equations_of_motion(fig):
    """§5 (829-831): the points of action [E''], [E'''], [E*] enter the links' equations of motion: (37)-(39)
    take the road forces' moments at them; nothing the block gives is left unconsumed."""
    drawn = mermaid_edges()
    assert ("E2", "wheel") in drawn, "[E''], [E'''], [E*] -> the equations of motion is not drawn"
    assert drawn[("E2", "wheel")] == ("-->", "E'', E''', E*")
    assert fig.edges[("E2", "wheel")] == tuple(sorted(c for p in graph.NAMED_POINTS.values() for c in p))
    assert "E2" not in fig.unconsumed


def test_the_wheels_moments_are_taken_at_the_points_of_action():
    """The relation INLINE draws E2 -> wheel by: the lever arms of (37)-(39) (motion.arms) are the points of
    action of (31)-(33) less K, K being E' - Δ_u y_r + r_e z_r (E' - K = (0, Δ_u, -r_e) in the wheel frame)."""
    names, _ = graph.INLINE[("E2", "wheel")]
    assert names == wheel.force_application_points.outputs
    k = sympy.Matrix(sympy.symbols("x_K y_K z_K", real=True))
    points = wheel.force_application_points(e_p_r=k + sympy.Matrix([0, sym("Delta_u"), -sym("r_e")]))
    lever = motion.arms()
    for row, force in ((0, "N"), (1, "C"), (1, "R"), (2, "S_C")):
        assert (points[row, :].T - k - lever[force]).applyfunc(sympy.expand) == sympy.zeros(3, 1), force


def test_the_kingpin_rotation_bears_on_the_tyre_deformation(fig):
    """§5 (827): the kingpin rotation angle [R], with [S] and [K], bears on the tyre's deformation [T].  The
    model has no path from [R] to [T] ((11) gives α_K from the steer angle α, which [T] takes from the
    steering), so the relation is drawn, and drawn as not computed."""
    drawn = mermaid_edges()
    assert ("R", "T") in drawn, "[R] -> [T] is not drawn"
    assert drawn[("R", "T")][0] == "-.->" and ("R", "T") in fig.uncomputed
    assert graph.path(fig.edges, "R", "T") is None
    assert graph.path(fig.edges, "S", "T") and graph.path(fig.edges, "K", "T")


def test_the_bodys_motion_is_fed_back(fig):
    """§5 (831): the body receives the loads and its motion is fed back, as speed and slip angle or as
    translation and rotation.  The body's equations of motion are not in the model: the feedback is drawn,
    from the node the loads reach to the body-motion input, as not computed; the input's edges are computed."""
    drawn = mermaid_edges()
    assert ("body", "body_motion") in drawn, "the body's motion fed back is not drawn"
    assert drawn[("body", "body_motion")][0] == "-.->"
    assert drawn[("arms", "body")][0] == "-->"
    assert not [e for e, (arrow, _) in drawn.items() if e[0] == "body" and arrow == "-->"], "nothing computes it"
    arrow, label = drawn[("body_motion", "V")]
    assert arrow == "-->" and {"V", "beta"} <= set(label.split(", ")), "speed and slip angle"
    assert drawn[("body", "rear")][0] == "-.->", "and on to the rear wheel system"


def test_the_motion_is_marked_not_computed(fig):
    """The links' equations of motion determine the front wheel system's motion (§5, 831) by integration in
    time, outside the instant the graph draws: those edges are not computed, not 'integrated', and they name
    what determines the motion (frontwheel.motion's WheelSystem.rate and its linear model)."""
    drawn = mermaid_edges()
    assert not [e for e, (_, label) in drawn.items() if "integrated" in label]
    for b in graph.groups()["motion"]:
        assert drawn[(b, "link_motion")][0] == "-.->", b
        assert "WheelSystem.rate" in fig.uncomputed[(b, "link_motion")]
        assert "linearise" in drawn[(b, "link_motion")][1]
    assert not [e for e, (arrow, _) in drawn.items() if e[1] == "link_motion" and arrow == "-->"]
    assert not [e for e in fig.edges if e[1] == "link_motion"]
    legend = FIG22.read_text(encoding="utf-8").split("```mermaid")[1].split("## Blocks")[0]
    assert "(solid) | computed by the model" in legend and "(dotted, red) | stated by §5, not computed" in legend


def _paper_words(text, paper_text):
    lines = paper_text.splitlines()
    return "".join(lines[n - 1] for n in text.lines)


def test_every_relation_section_5_states_is_drawn(fig, paper_text):
    """Every relation of STATED is §5's words at its lines, and the diagram draws it: a path of solid
    (computed) edges from a block of each source to a block of each destination, or, declared not computed,
    a dotted edge between each.  Every block label §5 names is a block's, in that block's words."""
    drawn = mermaid_edges()
    solid = [e for e, (arrow, _) in drawn.items() if arrow == "-->"]
    named = graph.groups()
    assert fig.stated and len(fig.stated) == len(graph.STATED)
    for s, pairs in fig.stated:
        assert s.text.quote in _paper_words(s.text, paper_text), s.says
        for (a, b), found in pairs.items():
            xs, ys = named.get(a, (a,)), named.get(b, (b,))
            if s.not_computed:
                assert found is None
                assert all(drawn[(x, y)][0] == "-.->" for x in xs for y in ys), (a, b)
            else:
                assert found and found[0] in xs and found[-1] in ys, (a, b)
                assert graph.path(solid, found[0], found[-1]), f"{a} -> {b} not along the drawn edges"
    labels = {lab for b in graph.BLOCKS for lab in b.labels if lab.startswith("[")}
    section = "".join(paper_text.splitlines()[n - 1] for n in (827, 829))
    assert set(re.findall(r"\[[A-Za-z_'*]+\]", section)) == labels
    for b in graph.BLOCKS:
        if b.text:
            assert b.text.quote in _paper_words(b.text, paper_text), b.id
            assert all(lab in b.text.quote for lab in b.labels if lab.startswith("[")), b.id


def test_a_stated_relation_must_be_computed_or_declared(fig):
    """A relation §5 states that the model has no path for is refused unless declared not computed, and a
    declaration 'not computed' is refused where the model has a path."""
    present = {b.id for b in graph.BLOCKS}
    r_to_t = next(s for s in graph.STATED if s.src == ("R",) and s.dst == ("T",))
    with pytest.raises(ValueError, match=r"R -> T.*not declared not computed"):
        graph.stated_relations(fig.edges, present, [dataclasses.replace(r_to_t, not_computed="")])
    s_to_t = graph.Stated(("S",), ("T",), "test", r_to_t.text, not_computed="test", label="test")
    with pytest.raises(ValueError, match=r"S -> T: declared not computed, but the model has S -> T"):
        graph.stated_relations(fig.edges, present, [s_to_t])
    # a group is any of its blocks; a block with no audited equation yet leaves its relation out
    stated = [graph.Stated(("F_s",), ("motion",), "test", r_to_t.text)]
    assert graph.stated_relations(fig.edges, present, stated)[0][0][1] == {("F_s", "motion"): ("F_s", "arms")}
    assert graph.stated_relations(fig.edges, present - {"R"}, [r_to_t]) == (((r_to_t, {("R", "T"): None}),), {})


# --- the generated file -------------------------------------------------------------------------

def mermaid_lines():
    text = FIG22.read_text(encoding="utf-8")
    blocks = re.findall(r"^```mermaid\n(.*?)^```$", text, re.S | re.M)
    assert len(blocks) == 1
    return blocks[0].splitlines()


ID = r"[A-Za-z][A-Za-z0-9_]*"
LABEL = r'"[^"]*"'
RESERVED = {"end", "graph", "flowchart", "subgraph", "click", "style", "class", "classDef", "linkStyle", "direction"}


def mermaid_edges():
    """{(src, dst): (arrow, label)} of the diagram's edges (each pair once: test_mermaid_is_well_formed)."""
    edges = [re.fullmatch(rf'    ({ID}) (-->|-\.->)\|"([^"]*)"\| ({ID})', line) for line in mermaid_lines()]
    return {(m[1], m[4]): (m[2], m[3]) for m in edges if m}


def test_mermaid_is_well_formed():
    lines = mermaid_lines()
    assert lines[0] == "flowchart LR"
    declared, edges, arrows, clicks, styled = [], [], [], [], []
    for line in lines[1:]:
        if m := re.fullmatch(rf"    ({ID})(\[{LABEL}\]|\(\[{LABEL}\]\))", line):
            declared.append(m[1])
        elif m := re.fullmatch(rf"    ({ID}) (-->|-\.->)\|{LABEL}\| ({ID})", line):
            edges.append((m[1], m[3]))
            arrows.append(m[2])
        elif m := re.fullmatch(rf'    click ({ID}) "AUDIT\.md#[^"\s]+" {LABEL}', line):
            clicks.append(m[1])
        elif m := re.fullmatch(r"    linkStyle (\d+(?:,\d+)*) stroke:#[0-9a-f]{6}[,:a-z0-9#-]*", line):
            styled.append([int(i) for i in m[1].split(",")])
        else:
            pytest.fail(f"not a node, edge, style or click line: {line!r}")
    assert len(declared) == len(set(declared)) and not RESERVED & set(declared)
    assert all(a in declared and b in declared for a, b in edges), "an edge to an undeclared node"
    assert set(clicks) <= set(declared) and len(clicks) == len(set(clicks))
    assert {b.id for b in graph.BLOCKS} <= set(declared)
    assert len(edges) == len(set(edges))
    # the one style line colours exactly the dotted (not computed) edges, by their index among the edges
    assert styled == [[i for i, a in enumerate(arrows) if a == "-.->"]]


def test_every_audit_link_resolves():
    audit = AUDIT.read_text(encoding="utf-8")
    anchors = {graph.github_anchor(h) for h in re.findall(r"^#{1,6} (.+)$", audit, re.M)}
    targets = re.findall(r"AUDIT\.md#([^\s\")]+)", FIG22.read_text(encoding="utf-8"))
    assert targets
    missing = sorted(set(targets) - anchors)
    assert not missing, f"links to sections AUDIT.md does not have: {missing}"
    # every audited equation is linked
    numbers = {int(n) for n in re.findall(r"^## \((\d+)\)", audit, re.M)}
    linked = {int(n) for n in re.findall(r"\[\((\d+)\)\]\(AUDIT\.md#", FIG22.read_text(encoding="utf-8"))}
    assert linked == numbers
    # and the links within the file
    text = FIG22.read_text(encoding="utf-8")
    own = {graph.github_anchor(h) for h in re.findall(r"^#{1,6} (.+)$", text, re.M)}
    inner = re.findall(r"\]\(#([^)\s]+)\)", text)
    assert inner and set(inner) <= own, sorted(set(inner) - own)


def test_github_anchor():
    assert graph.github_anchor("(8) ground steer angle α_R: `verified`") == "8-ground-steer-angle-α_r-verified"
    assert graph.github_anchor("(30) contact centre E' (x, y, z)") == "30-contact-centre-e-x-y-z"
    # the heading derive/graph.py links is the one AUDIT.md.j2 writes
    heading = graph.section_heading({"number": 8, "title": "ground steer angle α_R", "verdict": "verified"})
    assert f"## {heading}" in AUDIT.read_text(encoding="utf-8")
