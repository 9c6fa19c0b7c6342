"""Geometry input: Chrono JSON and the project's TOML, clear errors, and the paper's description."""
import dataclasses
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

import frontwheel as fw
from frontwheel import geometry as geo
from frontwheel.io import toml as io_toml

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
def test_toml_round_trips_exactly(name, tmp_path):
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
        for f in geo.PITMAN_FIELDS:
            np.testing.assert_array_equal(getattr(back.steering, f), getattr(g.steering, f))
    assert geo.to_toml(back) == geo.to_toml(g)
    assert geo.load(path).name == g.name


def test_toml_is_read_by_tomllib_or_on_python_3_10_by_tomli(monkeypatch, tmp_path):
    """The standard library's tomllib from Python 3.11; before it, tomli, the package tomllib was made from (a
    stand-in here: this interpreter is not 3.10); read_toml reads through the parser chosen."""
    import sys
    import tomllib
    import types

    assert io_toml.parser((3, 11)) is tomllib and io_toml.parser((3, 12)) is tomllib
    stand_in = types.SimpleNamespace(loads=tomllib.loads, TOMLDecodeError=tomllib.TOMLDecodeError)
    monkeypatch.setitem(sys.modules, "tomli", stand_in)
    assert io_toml.parser((3, 10)) is stand_in
    read = []
    monkeypatch.setattr(io_toml, "parser", lambda: read.append(1) or stand_in)
    p = tmp_path / "g.toml"
    geo.write_toml(geo.example("sedan"), p)
    assert geo.read_toml(p).name == "Sedan DoubleWishbone" and read == [1]
    p.write_text("format = ")
    with pytest.raises(geo.GeometryError, match="not valid TOML"):
        geo.read_toml(p)


def test_tomli_is_a_dependency_on_python_3_10_alone():
    from importlib.metadata import requires

    assert 'tomli>=1.1; python_version < "3.11"' in requires("frontwheel")


def _chrono(tmp_path, edit, name="Sedan_DoubleWishbone.json"):
    d = json.loads((DATA / name).read_text())
    edit(d)
    p = tmp_path / "edited.json"
    p.write_text(json.dumps(d))
    return p


@pytest.mark.parametrize("edit,message", [
    (lambda d: d["Lower Control Arm"].pop("Location Upright"), "missing field 'Lower Control Arm' / 'Location Upright'"),
    # json.dumps writes NaN, which Chrono's reader (RapidJSON without kParseNanAndInfFlag) rejects
    (lambda d: d["Tierod"].__setitem__("Location Upright", [0.1, float("nan"), 0.0]), "NaN is not a JSON number"),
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


# --- files as Chrono reads them, and nothing looser ------------------------------------------------

CHRONO_FILES = ["Sedan_DoubleWishbone.json", "Generic_DoubleWishbone.json", "HMMWV_DoubleWishboneFront.json",
                "audi_DoubleWishbone.json", "van_DoubleWishboneFront.json", "Polaris_Front_DoubleWishbone.json"]


def _shared(name):
    if not (SHARED / name).is_file():
        pytest.skip(f"{name} is not in {SHARED}; set FRONTWHEEL_DATA")
    return SHARED / name


@pytest.mark.parametrize("name", CHRONO_FILES)
def test_real_chrono_corners_load_and_solve(name):
    from frontwheel import closure
    g = geo.from_chrono(_shared(name), 0.35)
    c = closure.solve(g, np.linspace(-0.05, 0.05, 5), 0.0, 1.0)
    assert np.all(c.ok)


def test_polaris_with_line_comments_reads_as_chrono_reads_it():
    p = _shared("Polaris_Front_DoubleWishbone.json")
    assert "//" in p.read_text()
    g = geo.from_chrono(p, 0.33)
    assert g.spring_free_length == 0.475653  # "Free Length": 0.475653, //0.33655,


SEDAN_TEXT = (DATA / "Sedan_DoubleWishbone.json").read_text()


def _sedan_variant(tmp_path, text, name="v.json"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_line_and_block_comments_are_whitespace(tmp_path):
    text = ("// a line comment\n/* a block\n comment */" + SEDAN_TEXT.replace('"Name"', '/* here */ "Name" // and here\n', 1)
            .replace('"Template"', '"Template" /* between key and colon */', 1))
    g = geo.from_chrono(_sedan_variant(tmp_path, text), 0.3)
    ref = geo.from_chrono(DATA / "Sedan_DoubleWishbone.json", 0.3)
    np.testing.assert_array_equal(g.lower_ball, ref.lower_ball)
    assert g.name == ref.name
    # comment markers inside strings are text
    g = geo.from_chrono(_sedan_variant(tmp_path, SEDAN_TEXT.replace('"Sedan DoubleWishbone"', '"a // b /* c */"', 1)), 0.3)
    assert g.name == "a // b /* c */"


@pytest.mark.parametrize("edit,message", [
    (lambda t: t.replace('"Name"', '/* never closed "Name"', 1), "never closed"),
    (lambda t: t.replace('"Name"', '# hash "Name"', 1), "not valid JSON"),
    (lambda t: t.replace("]", ", ]", 1), "not valid JSON"),  # trailing comma: kParseTrailingCommasFlag not set
    (lambda t: t.rstrip()[:-1].rstrip() + ",\n}", "not valid JSON"),
    (lambda t: t.replace("0.51", "Infinity", 1), "Infinity is not a JSON number"),
    (lambda t: t.replace('"Name"', '"Type": 1, "Name"', 1), "appears twice"),
    (lambda t: t.replace("0.51", "1" * 400, 1), "too big for a double"),
    (lambda t: t.replace("0.51", "1e400", 1), "too big for a double"),
    (lambda t: t.replace('"Name"', '"Deep": ' + "[" * 100000 + "]" * 100000 + ', "Name"', 1), "nested too deeply"),
])
def test_what_chrono_rejects_is_rejected(tmp_path, edit, message):
    with pytest.raises(geo.GeometryError, match=message):
        geo.from_chrono(_sedan_variant(tmp_path, edit(SEDAN_TEXT)), 0.3)


@pytest.mark.parametrize("suffix", [".json", ".toml"])
@pytest.mark.parametrize("encode,message", [
    (lambda t: t.replace("Sedan", "Séd\xe0n").encode("latin-1"), "not a UTF-8 text"),
    (lambda t: t.encode("utf-16"), "UTF-16 or Latin-1 file must be converted"),
    (lambda t: bytes(range(256)) * 4, "not a UTF-8 text"),
    (lambda t: b"\x00" * 64, "not valid"),
])
def test_files_that_are_not_utf8_text_are_a_geometry_error(tmp_path, suffix, encode, message):
    text = SEDAN_TEXT if suffix == ".json" else geo.to_toml(geo.example("sedan"))
    p = tmp_path / f"g{suffix}"
    p.write_bytes(encode(text))
    with pytest.raises(geo.GeometryError, match=message) as exc:
        geo.load(p, 0.3)
    assert str(p) in str(exc.value)


@pytest.mark.parametrize("edit,message", [
    (lambda t: t.replace('[steering]\ntype = "rack"', "").replace("[points]", "steering = 5\n[points]"),
     "steering: expected a table"),
    (lambda t: t.replace("wheel_radius = 0.3266", "wheel_radius = " + "1" * 400), "wheel_radius.*too large"),
    (lambda t: t.replace('source = ', 'source = 5 #'), "source: expected a string"),
    (lambda t: t.replace("lower_ball = [0.0, 0.77, -0.32]", "lower_ball = [0.0, 0.77, " + "[" * 3000 + "]" * 3000 + "]"),
     "not valid"),
])
def test_hostile_toml_is_a_geometry_error(tmp_path, edit, message):
    p = tmp_path / "g.toml"
    text = geo.to_toml(geo.example("sedan"))
    new = edit(text)
    assert new != text
    p.write_text(new)
    with pytest.raises(geo.GeometryError, match=message):
        geo.read_toml(p)


def _with_point(d, section, key, value):
    d[section][key] = value


@pytest.mark.parametrize("edit,message", [
    (lambda d: _with_point(d, "Lower Control Arm", "Location Upright", [False, True, True]), "expected three numbers"),
    (lambda d: _with_point(d, "Lower Control Arm", "Location Upright", ["0", "0.77", "-0.32"]), "expected three numbers"),
    (lambda d: _with_point(d, "Lower Control Arm", "Location Upright", [0.0, 0.77, -0.32, 0.0]), "expected three numbers"),
    (lambda d: d.__setitem__("Camber Angle (deg)", 90), r"camber_deg: 90° is beyond ±15°"),
    (lambda d: d.__setitem__("Camber Angle (deg)", 1e300), r"beyond ±15°"),
    (lambda d: d.__setitem__("Camber Angle (deg)", True), r"camber_deg.*expected a number"),
    (lambda d: d.__setitem__("Toe Angle (deg)", 180), r"toe_deg: 180° is beyond ±10°"),
    # pivots 10 nm apart: the lower arm's body pivots, the tie rod
    (lambda d: _with_point(d, "Lower Control Arm", "Location Chassis Back",
                           [v + 1e-8 for v in d["Lower Control Arm"]["Location Chassis Front"]]),
     r"lower arm's body pivots .* is 1.73205e-05 mm long: shorter than 10 mm"),
    (lambda d: _with_point(d, "Tierod", "Location Chassis", [v + 1e-8 for v in d["Tierod"]["Location Upright"]]),
     r"tie rod H-I .* shorter than 10 mm"),
    # a 10^6 m arm: a hardpoint that far out
    (lambda d: _with_point(d, "Lower Control Arm", "Location Upright", [0.0, 1e6, -0.32]), r"more than 10 m"),
    (lambda d: _with_point(d, "Lower Control Arm", "Location Upright", [0.0, 4.0, -0.32]), r"longer than 3 m"),
])
def test_what_no_real_corner_has_is_rejected_with_the_bound(tmp_path, edit, message):
    with pytest.raises(geo.GeometryError, match=message):
        geo.from_chrono(_chrono(tmp_path, edit), 0.3)


@pytest.mark.parametrize("radius,message", [(1e-300, "outside 0.1 m to 2 m"), (1e300, "outside 0.1 m to 2 m"),
                                            (0.05, "outside 0.1 m to 2 m"), (True, "expected a number")])
def test_tyre_radius_outside_the_stated_range_is_rejected(radius, message):
    with pytest.raises(geo.GeometryError, match=message):
        geo.example("sedan", radius)


def test_numpy_points_keep_working_but_not_bool_or_string_arrays():
    g = geo.example("sedan")
    geo.DoubleWishbone(**{**{f.name: getattr(g, f.name) for f in dataclasses.fields(g)}, "lower_ball": np.array([0, 0.77, -0.32])})
    for bad in (np.array([False, True, True]), np.array(["0", "0.77", "-0.32"])):
        with pytest.raises(geo.GeometryError, match="expected three numbers"):
            geo.DoubleWishbone(**{**{f.name: getattr(g, f.name) for f in dataclasses.fields(g)}, "lower_ball": bad})


def test_missing_radius_is_its_own_error():
    with pytest.raises(geo.MissingRadius):
        geo.example("generic")
    with pytest.raises(geo.MissingRadius):
        geo.from_chrono(DATA / "Sedan_DoubleWishbone.json", None)


@pytest.mark.parametrize("section,key", [("Shock", "Location Chassis"), ("Shock", "Location Arm"),
                                         ("Spindle", "COM"), ("Upright", "COM")])
@pytest.mark.parametrize("value", [[False, True, True], ["0", "0.5", "0.2"], [0.1, 0.2], [0.1, 0.2, 0.3, 0.4], 5.0])
def test_every_point_of_a_chrono_file_must_be_three_numbers_even_one_not_read(tmp_path, section, key, value):
    """The shock's hardpoints (the spring's are read, the shock's not) and the bodies' centres of mass: Chrono
    reads them as vectors, and booleans or strings are not numbers."""
    def edit(d):
        d[section][key] = value
    where = f"{section} / {key}"
    p = _chrono(tmp_path, edit)
    with pytest.raises(geo.GeometryError, match=where):
        geo.from_chrono(p, 0.3)


def test_every_point_of_a_pitman_file_must_be_three_numbers(tmp_path):
    for section, key in (("Tierod Locations", "Pitman Side"), ("Universal Joint", "Direction Arm"),
                         ("Steering Link", "COM")):
        d = json.loads((DATA / "HMMWV_PitmanArm.json").read_text())
        d[section][key] = [False, True, True]
        p = tmp_path / "pitman.json"
        p.write_text(json.dumps(d))
        with pytest.raises(geo.GeometryError, match=f"{section} / {key}"):
            geo.pitman_from_chrono(p)


def _mirrored(d):
    """The Sedan's file with every y negated: the right corner's points given as the left's."""
    for section in d.values():
        if isinstance(section, dict):
            for key, v in section.items():
                if key.startswith("Location") or key == "COM":
                    section[key] = [v[0], -v[1], v[2]]


def _swapped(d):
    d["Upper Control Arm"], d["Lower Control Arm"] = d["Lower Control Arm"], d["Upper Control Arm"]


@pytest.mark.parametrize("edit,message", [(_mirrored, "inboard of the lower arm's body pivots"),
                                          (_swapped, "upper ball joint is below the lower")])
def test_a_geometry_that_does_not_assemble_at_its_own_design_pose_is_refused(tmp_path, edit, message):
    """The Sedan with every y negated, or its arms swapped: every state failed (a sweep exited 0 with every row
    not ok); refused when it is read, with the closure's reason and what looks wrong."""
    with pytest.raises(geo.GeometryError, match="the design pose does not assemble") as exc:
        geo.from_chrono(_chrono(tmp_path, edit), 0.3)
    assert message in str(exc.value)
    g = geo.example("sedan")
    p = tmp_path / "g.toml"
    geo.write_toml(g, p)
    text = p.read_text()
    for name in geo.POINTS:  # the same in the project's TOML
        v = getattr(g, name)
        text = text.replace(io_toml._toml_value(v), io_toml._toml_value([v[0], -v[1], v[2]]))
    p.write_text(text)
    with pytest.raises(geo.GeometryError, match="the design pose does not assemble"):
        geo.read_toml(p)


@pytest.mark.parametrize("name", ["del\x7fhere", "nul\x00 and \x1f", "tab\there, line\nbreak", 'quote " and \\ back',
                                  "\u2028 \U0001f697 Séd\u00e0n", "\x80\x85\x9f C1 controls, \x0b\x0c\x1c"])
def test_toml_round_trips_any_text_in_the_name_and_source(tmp_path, name):
    from dataclasses import replace

    g = replace(geo.example("sedan"), name=name, source=name[::-1])
    p = tmp_path / "g.toml"
    geo.write_toml(g, p)
    back = geo.read_toml(p)
    assert (back.name, back.source) == (g.name, g.source)


def test_a_name_that_is_not_text_is_refused(tmp_path):
    """A lone surrogate (from a JSON escape, or a file name's undecodable bytes) is no text: TOML and UTF-8
    cannot hold it, so the geometry would not round-trip (write_toml raised UnicodeEncodeError)."""
    from dataclasses import replace

    g = geo.example("sedan")
    for bad in ("\ud800", "a\udcff"):
        with pytest.raises(geo.GeometryError, match="name: .*lone surrogate"):
            replace(g, name=bad)
        with pytest.raises(geo.GeometryError, match="source: .*lone surrogate"):
            replace(g, source=bad)
    p = _chrono(tmp_path, lambda d: d.__setitem__("Name", "\ud83d"))
    with pytest.raises(geo.GeometryError, match="name: .*lone surrogate"):
        geo.from_chrono(p, 0.3)
    # a file whose name is not UTF-8: its stem, the default name, is read with U+FFFD for what does not decode
    text = (DATA / "Sedan_DoubleWishbone.json").read_text().replace('"Name":', '"Nom":')
    odd = Path(os.fsdecode(bytes(tmp_path) + b"/car\xff.json"))
    odd.write_text(text)
    g = geo.from_chrono(odd, 0.3)
    assert g.name == "car\ufffd"
    geo.write_toml(g, tmp_path / "car.toml")
    assert geo.read_toml(tmp_path / "car.toml").name == "car\ufffd"
