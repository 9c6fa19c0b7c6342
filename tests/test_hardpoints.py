"""Geometry input: Chrono JSON and the project's TOML, clear errors, and the paper's description."""
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

import frontwheel as fw
from frontwheel import geometry as geo

DATA = Path(geo.__file__).parent / "data" / "chrono"
SHARED = Path(os.environ.get("FRONTWHEEL_DATA", Path(__file__).resolve().parents[2] / "shared" / "data" / "chrono"))
RADIUS = {"generic": 0.35}


def examples():
    return {name: geo.example(name, RADIUS.get(name)) for name in geo.EXAMPLES}


def test_shipped_data_sets_are_chrono_verbatim():
    if not SHARED.is_dir():
        if os.environ.get("CI") == "true":
            pytest.fail(f"the shared data sets are not at {SHARED} (FRONTWHEEL_DATA)")
        pytest.skip(f"the shared data sets are not at {SHARED}; set FRONTWHEEL_DATA")
    for name in ("Sedan_DoubleWishbone.json", "Generic_DoubleWishbone.json", "HMMWV_DoubleWishboneFront.json",
                 "HMMWV_PitmanArm.json"):
        assert (DATA / name).read_bytes() == (SHARED / name).read_bytes(), name
    assert "BSD" in (DATA / "README.md").read_text() and "Project Chrono" in (DATA / "LICENSE").read_text()


def test_examples_load_with_their_provenance():
    ex = examples()
    assert ex["sedan"].wheel_radius == 0.3266 and isinstance(ex["sedan"].steering, geo.RackSteering)
    assert ex["hmmwv"].wheel_radius == 0.467 and isinstance(ex["hmmwv"].steering, geo.PitmanSteering)
    np.testing.assert_array_equal(ex["sedan"].lower_ball, [0.0, 0.77, -0.32])
    assert ex["sedan"].spring_free_length == 0.51
    for g in ex.values():
        assert "Chrono" in g.source
    with pytest.raises(geo.GeometryError, match="no tyre radius"):
        geo.example("generic")
    with pytest.raises(geo.GeometryError, match="no example"):
        geo.example("beetle")


def test_hmmwv_pitman_linkage_is_placed_in_the_suspension_frame():
    st = geo.example("hmmwv").steering
    # the revolute axis (0, 0, 1) of the steering frame, pitched 18.5° about +y
    np.testing.assert_allclose(st.pitman_axis, [math.sin(math.radians(18.5)), 0.0, math.cos(math.radians(18.5))],
                               atol=1e-7)
    # the Pitman arm's end 0.129 m from its pivot; the idler arm the same, 0.574 m across
    assert np.linalg.norm(st.pitman_end - st.pitman_pivot) == pytest.approx(0.129, abs=1e-12)
    assert st.pitman_end[1] - st.idler_end[1] == pytest.approx(0.574, abs=1e-12)
    # placed by hand: the steering frame at (1.24498, 0, 0.101322) in the vehicle, pitched 18.5° about +y
    # (x' = x cos + z sin, z' = -x sin + z cos), the suspension at x = 1.688965
    c, sn = math.cos(math.radians(18.5)), math.sin(math.radians(18.5))
    np.testing.assert_allclose(st.pitman_end, [1.24498 + 0.129 * c - 1.688965, 0.249, 0.101322 - 0.129 * sn], atol=2e-8)
    np.testing.assert_allclose(st.idler_pivot, [1.24498 - 1.688965, -0.325, 0.101322], atol=1e-12)
    # a quarter turn takes the Pitman arm's end round to the axis × arm direction
    r = st.pitman_end - st.pitman_pivot
    np.testing.assert_allclose(st.link_translation(math.pi / 2), np.cross(st.pitman_axis, r) - r, atol=1e-15)
    h = 1e-6
    np.testing.assert_allclose(st.link_rate(0.2), (st.link_translation(0.2 + h) - st.link_translation(0.2 - h)) / (2 * h),
                               atol=1e-9)


@pytest.mark.parametrize("name", sorted(geo.EXAMPLES))
@pytest.mark.parametrize("parser", ["tomllib", "subset"])
def test_toml_round_trips_exactly(name, parser, tmp_path, monkeypatch):
    if parser == "subset":
        monkeypatch.setattr(geo, "_parse_toml", geo._parse_toml_subset)
    else:
        pytest.importorskip("tomllib")
    g = examples()[name]
    path = tmp_path / f"{name}.toml"
    geo.write_toml(g, path)
    back = geo.read_toml(path)
    for f in geo.POINTS:
        np.testing.assert_array_equal(getattr(back, f), getattr(g, f))
    assert (back.name, back.wheel_radius, back.camber_deg, back.toe_deg, back.spring_free_length, back.source) == \
        (g.name, g.wheel_radius, g.camber_deg, g.toe_deg, g.spring_free_length, g.source)
    assert type(back.steering) is type(g.steering)
    if isinstance(g.steering, geo.PitmanSteering):
        for f in geo._PITMAN_FIELDS:
            np.testing.assert_array_equal(getattr(back.steering, f), getattr(g.steering, f))
    assert geo.to_toml(back) == geo.to_toml(g)
    assert geo.load(path).name == g.name


def test_subset_parser_agrees_with_tomllib_on_the_format():
    tomllib = pytest.importorskip("tomllib")
    for g in examples().values():
        text = geo.to_toml(g)
        assert geo._parse_toml_subset(text, "x") == tomllib.loads(text)


def _chrono(tmp_path, edit, name="Sedan_DoubleWishbone.json"):
    d = json.loads((DATA / name).read_text())
    edit(d)
    p = tmp_path / "edited.json"
    p.write_text(json.dumps(d))
    return p


@pytest.mark.parametrize("edit,message", [
    (lambda d: d["Lower Control Arm"].pop("Location Upright"), "missing field 'Lower Control Arm' / 'Location Upright'"),
    (lambda d: d["Tierod"].__setitem__("Location Upright", [0.1, float("nan"), 0.0]), "Tierod / Location Upright.*must be finite"),
    (lambda d: d["Tierod"].__setitem__("Location Upright", [0.1, 0.2]), "Tierod / Location Upright.*expected three numbers"),
    (lambda d: d["Lower Control Arm"].__setitem__("Location Chassis Back", [0.2, 0.42, -0.27]),
     "lower_front and lower_back coincide"),
    (lambda d: d["Tierod"].__setitem__("Location Upright", [-0.2, 0.42, -0.12]), "zero-length tie rod"),
    (lambda d: d["Spring"].__setitem__("Location Arm", [-0.04, 0.52, 0.23]), "zero-length spring"),
    (lambda d: d["Upper Control Arm"].__setitem__("Location Upright", [0.05, 0.43, 0.1]),
     "upper_ball .*lies on the upper arm's axis"),
    (lambda d: d.__setitem__("Template", "MacPhersonStrut"), "expected a Chrono DoubleWishbone"),
])
def test_bad_geometry_is_a_clear_error_naming_the_point(tmp_path, edit, message):
    with pytest.raises(geo.GeometryError, match=message):
        geo.from_chrono(_chrono(tmp_path, edit), 0.3)


def test_bad_toml_is_a_clear_error(tmp_path):
    p = tmp_path / "g.toml"
    geo.write_toml(geo.example("sedan"), p)
    text = p.read_text()
    p.write_text("\n".join(l for l in text.splitlines() if not l.startswith("wheel_centre")))
    with pytest.raises(geo.GeometryError, match="missing field points.wheel_centre"):
        geo.read_toml(p)
    p.write_text(text.replace("wheel_radius = 0.3266", "wheel_radius = -1.0"))
    with pytest.raises(geo.GeometryError, match="wheel_radius: must be positive"):
        geo.read_toml(p)
    p.write_text(text.replace('type = "rack"', 'type = "worm"'))
    with pytest.raises(geo.GeometryError, match="steering.type"):
        geo.read_toml(p)
    with pytest.raises(geo.GeometryError, match="expected a .toml or Chrono .json"):
        geo.load(tmp_path / "g.txt")
    with pytest.raises(geo.GeometryError, match="cannot read"):
        geo.load(tmp_path / "absent.toml")


@pytest.mark.parametrize("name", sorted(geo.EXAMPLES))
def test_paper_description_gives_back_the_hardpoints(name):
    """The paper's angles and lengths rebuild every hardpoint through the frames (2), (3), (6)
    and the spindle (10)."""
    g = examples()[name]
    d = geo.describe(g)
    p = d.points
    # O is the foot of A on the lower arm's axis; the arm frame (2) puts A at (0, l_L, 0)
    np.testing.assert_allclose(fw.lower_arm_frame(d.theta_L, d.phi_L, d.theta_oa).T @ [0, d.l_L, 0], p["a"], atol=1e-14)
    np.testing.assert_allclose(fw.upper_arm_frame(d.theta_U, d.phi_U, d.theta_bc).T @ [0, d.l_U, 0] + d.c, p["b"],
                               atol=1e-14)
    np.testing.assert_allclose(p["a"] + d.origin, g.lower_ball, atol=1e-15)
    # the kingpin axis is z_K of (6), with caster and inclination (5)
    m_K = fw.kingpin_frame(d.lam, d.theta_K)
    np.testing.assert_allclose(m_K[2], (p["b"] - p["a"]) / d.l_B, atol=1e-15)
    assert d.theta_K == pytest.approx(math.atan(math.tan(d.gamma) * math.cos(d.lam)), abs=1e-15)
    # the spindle is (10) at (ε, α_K); J on the kingpin at l_J, K at l_K along the spindle, plus the offset
    s_K = fw.spindle_direction_kingpin(d.eps, d.alpha_K, 1.0)
    np.testing.assert_allclose(m_K.T @ s_K, g.spindle_axis, atol=1e-15)
    np.testing.assert_allclose(p["j"], p["a"] + d.l_J * m_K[2], atol=1e-15)
    off = p["k"] - p["j"] - d.l_K * g.spindle_axis
    assert np.linalg.norm(off) == pytest.approx(d.spindle_offset, abs=1e-15)
    assert abs(off @ g.spindle_axis) < 1e-14 and abs(off @ m_K[2]) < 1e-14  # the common perpendicular
    # G the foot of H on the kingpin; GH at φ_kh from JK about the kingpin
    assert abs((p["h"] - p["g"]) @ m_K[2]) < 1e-15
    gh = m_K @ (p["h"] - p["g"])
    turn = d.alpha_K + d.phi_kh
    np.testing.assert_allclose(gh, d.l_GH * np.array([-math.sin(turn), math.cos(turn), 0.0]), atol=1e-15)
    # the contact centre is one radius below the wheel centre, in the wheel plane
    e = p["e"] - p["k"]
    assert np.linalg.norm(e) == pytest.approx(g.wheel_radius, rel=1e-15) and abs(e @ g.spindle_axis) < 1e-15
    assert d.l_I == pytest.approx(np.linalg.norm(g.tierod_outer - g.tierod_inner), rel=1e-15)
    assert d.l_S == pytest.approx(np.linalg.norm(g.spring_body - g.spring_arm), rel=1e-15)
    assert d.l_P == pytest.approx(np.linalg.norm(g.spring_arm - d.origin), rel=1e-15)


def test_sedan_design_pose_in_the_paper_terms():
    """Read off the Sedan's hardpoints by hand: kingpin inclination atan(0.075 / 0.425) = 10.0°,
    caster atan(0.04 / 0.425) (B 40 mm behind A) = 5.4°, arm length |OA| (A 0.35 m outboard of the
    pivots, 50 mm lower)."""
    d = geo.describe(geo.example("sedan"))
    assert math.degrees(d.lam) == pytest.approx(math.degrees(math.atan2(0.075, 0.425)), abs=1e-12)
    assert math.degrees(d.gamma) == pytest.approx(math.degrees(math.atan2(0.04, 0.425)), abs=1e-12)
    assert d.l_B == pytest.approx(math.sqrt(0.04**2 + 0.075**2 + 0.425**2), rel=1e-15)
    assert 0 < d.theta_oa < math.radians(15)  # the arm slopes down to A


def test_design_toe_and_camber_turn_the_spindle_as_chrono_does():
    """Chrono (DoubleWishbone.cpp): spindle rotation Rz(-toe) Rx(-camber) for the left corner, spin axis
    its local +y."""
    from dataclasses import replace

    g = replace(geo.example("sedan"), toe_deg=2.0, camber_deg=3.0)
    t, c = math.radians(2.0), math.radians(3.0)
    rz = np.array([[math.cos(-t), -math.sin(-t), 0], [math.sin(-t), math.cos(-t), 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, math.cos(-c), -math.sin(-c)], [0, math.sin(-c), math.cos(-c)]])
    np.testing.assert_allclose(g.spindle_axis, rz @ rx @ [0.0, 1.0, 0.0], rtol=0, atol=1e-16)


def test_unknown_toml_fields_are_errors(tmp_path):
    p = tmp_path / "g.toml"
    geo.write_toml(geo.example("sedan"), p)
    text = p.read_text()
    p.write_text(text.replace("camber_deg = 0.0", "camber_dge = 2.0"))
    with pytest.raises(geo.GeometryError, match="unknown field.*camber_dge"):
        geo.read_toml(p)
    p.write_text(text.replace('type = "rack"', 'type = "rack"\nratio = 3.0'))
    with pytest.raises(geo.GeometryError, match=r"unknown field.*\[steering\].*ratio"):
        geo.read_toml(p)
