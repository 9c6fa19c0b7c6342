"""`frontwheel loads`: the CSV's columns, units and values against frontwheel.loads, ranges, errors."""
import csv

import numpy as np
import pytest

from frontwheel import cli, closure, geometry as geo, loads


def run(*args):
    """The command's exit status (argparse's own errors exit through SystemExit)."""
    try:
        return cli.main(["loads", *map(str, args)])
    except SystemExit as exc:
        return exc.code


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def test_loads_sweep_over_travel_and_lateral_force_on_the_sedan(tmp_path):
    out = tmp_path / "l.csv"
    assert run("sedan", "--travel", "-50:50:50", "--rack", "-10:10:10", "--fz", "2000:4000:2000", "--fy",
               "-3000:3000:3000", "--wheel-weight", "242", "--rolling", "40", "--csv", out) == 0
    rows = read(out)
    assert len(rows) == 3 * 3 * 2 * 3
    assert all(r["ok"] == "1" and r["rank"] == "15" and r["reason"] == "" for r in rows)
    # travel slowest, then steering, fz, fy
    assert [float(r["fy_N"]) for r in rows[:3]] == [-3000, 0, 3000] and float(rows[3]["fz_N"]) == 4000
    r = rows[-1]
    st = closure.solve(geo.example("sedan"), 0.05, 0.01, 1.0)
    ld = loads.solve(geo.example("sedan"), st, loads.spindle_loads(geo.example("sedan"), st, 4000.0, 3000.0,
                                                                   rolling=40.0, wheel_weight=242.0))
    checked = 0
    for col, column in cli.LOAD_COLUMNS.items():
        value = column.value
        if not isinstance(value, (cli.Field, cli.Magnitude)) or value.of != "loads" or value.kind != "g":
            continue
        want = np.linalg.norm(ld[value.name]) if isinstance(value, cli.Magnitude) else float(ld[value.name])
        assert float(r[col]) == pytest.approx(want, rel=1e-9, abs=1e-9), col
        checked += 1
    assert checked == 19  # every member force, moment and resultant
    assert float(r["spring_N"]) > 0  # compressed under load


def test_a_corner_without_load_carries_nothing_and_says_0(tmp_path):
    """No road force, no wheel weight: every member force is exactly zero, written 0 (the spring's
    -F_S of nothing once came out as "-0")."""
    out = tmp_path / "z.csv"
    assert run("sedan", "--travel", "-40:40:40", "--fz", "0", "--fy", "0", "--csv", out) == 0
    rows = read(out)
    forces = [c for c in rows[0] if c.endswith(("_N", "_Nm")) and c not in ("fz_N", "fy_N")]
    assert forces and all(r[c] == "0" for r in rows for c in forces), [(c, r[c]) for r in rows for c in forces
                                                                        if r[c] != "0"]


def test_loads_of_the_right_wheel_mirror_the_left(tmp_path):
    left, right = tmp_path / "l.csv", tmp_path / "r.csv"
    assert run("sedan", "--travel", "20", "--rack", "5", "--fz", "3000", "--fy", "1500", "--csv", left) == 0
    assert run("sedan", "--travel", "20", "--rack", "-5", "--fz", "3000", "--fy", "-1500", "--side", "right",
               "--csv", right) == 0
    (l,), (r,) = read(left), read(right)
    for col in ("tie_rod_N", "spring_N", "X_L_N", "Z_L_N", "lower_ball_joint_N"):
        assert float(r[col]) == pytest.approx(float(l[col]), rel=1e-9), col


def test_loads_runs_on_a_pitman_geometry(tmp_path):
    out = tmp_path / "h.csv"
    assert run("hmmwv", "--pitman", "-10:10:10", "--fz", "8000", "--csv", out) == 0
    rows = read(out)
    assert len(rows) == 3 and "pitman_deg" in rows[0] and all(r["ok"] == "1" for r in rows)


@pytest.mark.parametrize("argv,message", [
    (["--fz", "-100"], "--fz: the tyre's vertical load must be ≥ 0 N"),
    (["--fy", "1:2:0"], "--fy: STEP must be positive"),
    (["--rolling", "-3"], "--rolling: must be a finite force ≥ 0 N"),
    (["--wheel-weight", "nan"], "--wheel-weight: must be a finite force ≥ 0 N"),
    (["--fz", "0:5000:1", "--fy", "0:3000:1"], "more than the limit of 10,000,000 states"),
    (["--pitman", "3"], "this geometry has rack steering"),
])
def test_bad_input_is_one_line_and_status_2(argv, message, tmp_path, capsys):
    out = tmp_path / "x.csv"
    assert run("sedan", *argv, "--csv", out) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and err.startswith("frontwheel loads: ")
    assert not out.exists()


def test_a_state_that_does_not_assemble_is_a_row_with_its_reason(tmp_path, capsys):
    out = tmp_path / "x.csv"
    assert run("sedan", "--travel", "0:900:900", "--fz", "3000", "--csv", out) == 0
    ok, bad = read(out)
    assert ok["ok"] == "1" and bad["ok"] == "0" and bad["spring_N"] == "" and bad["reason"]
    assert "1 have no (or not every) member force" in capsys.readouterr().err


def test_help_lists_every_column_with_its_unit(capsys):
    with pytest.raises(SystemExit):
        cli.main(["loads", "--help"])
    text = capsys.readouterr().out
    for col, column in cli.LOAD_COLUMNS.items():
        assert f"  {col}" + (f" [{column.unit}]" if column.unit else "") in text


def test_the_command_line_refuses_the_road_forces_by_the_apis_own_rule(tmp_path, capsys, monkeypatch):
    """One validation: `frontwheel loads` asks frontwheel.loads.check_road_forces, in its options' names."""
    seen = []

    def check(**kw):
        seen.append(kw)
        raise ValueError("--fz: the API's own words")

    monkeypatch.setattr(loads, "check_road_forces", check)
    assert run("sedan", "--fz", "-100", "--csv", tmp_path / "x.csv") == 2
    assert "frontwheel loads: --fz: the API's own words" in capsys.readouterr().err
    assert seen and seen[0]["names"]["wheel_weight"] == "--wheel-weight" and seen[0]["finite"]


def test_ball_joint_travel_keeps_the_wheel_centres_travel_as_solved(tmp_path):
    """--ball-joint: the help says the CSV then has the wheel centre's travel as solved; so it has, beside Δz_a."""
    out = tmp_path / "b.csv"
    assert run("sedan", "--ball-joint", "--travel", "-30:30:30", "--fz", "3000", "--csv", out) == 0
    rows = read(out)
    assert [float(r["dz_a_mm"]) for r in rows] == [-30.0, 0.0, 30.0]
    c = closure.solve(geo.example("sedan"), np.array([-0.03, 0.0, 0.03]), 0.0, 1.0, travel_of="ball")
    np.testing.assert_allclose([float(r["wheel_travel_mm"]) for r in rows], 1e3 * c.wheel_travel, atol=1e-8)
    assert list(rows[0])[:3] == ["side", "wheel_travel_mm", "dz_a_mm"]


def test_loads_without_a_tyre_load_says_so(tmp_path, capsys):
    """No --fz: every member force is 0 (or the wheel's weight's); the command says that no load was given."""
    out = tmp_path / "z.csv"
    assert run("sedan", "--csv", out) == 0
    err = capsys.readouterr().err
    assert "no --fz" in err and "give --fz" in err and "wrote 1 states" in err
    assert run("sedan", "--fz", "0", "--csv", out) == 0  # a load of 0 asked for: no warning
    assert "warning" not in capsys.readouterr().err
