"""`frontwheel sweep`: every shipped data set, the CSV's columns and units, ranges, errors."""
import csv
import math
import subprocess
import sys

import numpy as np
import pytest

from frontwheel import cli, closure, geometry as geo

REQUIRED = ["wheel_travel_mm", "rack_mm", "steer_deg", "toe_in_deg", "camber_deg", "caster_deg", "kpi_deg",
            "kingpin_rotation_deg", "scrub_mm", "trail_mm", "spring_length_mm", "ok", "reason"]


def run(*args):
    return cli.main(["sweep", *map(str, args)])


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("name,steer", [("sedan", ["--rack", "-20:20:10"]), ("generic", ["--rack", "-20:20:10",
                                        "--radius", "350"]), ("hmmwv", ["--pitman", "-20:20:10"])])
def test_sweep_runs_on_every_shipped_data_set(name, steer, tmp_path):
    out = tmp_path / f"{name}.csv"
    assert run(name, "--travel", "-50:50:25", *steer, "--csv", out) == 0
    rows = read(out)
    assert len(rows) == 5 * 5 and set(REQUIRED) <= set(rows[0])
    assert all(r["ok"] == "1" and r["reason"] == "" for r in rows)
    # travel varies slowest; both ends included
    assert [float(r["wheel_travel_mm"]) for r in rows[::5]] == [-50, -25, 0, 25, 50]
    design = next(r for r in rows if float(r["wheel_travel_mm"]) == 0 and abs(float(r["rack_mm"])) < 1e-12)
    assert abs(float(design["steer_deg"])) < 1e-9 and abs(float(design["kingpin_rotation_deg"])) < 1e-9


def test_csv_values_are_the_closure_in_the_stated_units(tmp_path):
    out = tmp_path / "s.csv"
    assert run("sedan", "--travel", "30", "--rack", "-12", "--csv", out) == 0
    (row,) = read(out)
    c = closure.solve(geo.example("sedan"), 0.030, -0.012, 1.0)
    assert float(row["steer_deg"]) == pytest.approx(math.degrees(c.alpha), abs=1e-8)
    assert float(row["camber_deg"]) == pytest.approx(math.degrees(c.camber), abs=1e-8)
    assert float(row["toe_in_deg"]) == pytest.approx(-math.degrees(c.alpha), abs=1e-8)
    assert float(row["scrub_mm"]) == pytest.approx(1e3 * c.scrub_radius, abs=1e-7)
    assert float(row["spring_length_mm"]) == pytest.approx(1e3 * c.spring_length, abs=1e-7)
    assert row["side"] == "L"


def test_one_rack_travel_steers_both_wheels_the_same_way(tmp_path):
    left, right = tmp_path / "l.csv", tmp_path / "r.csv"
    assert run("sedan", "--rack", "10", "--csv", left) == 0 and run("sedan", "--rack", "10", "--side", "right",
                                                                   "--csv", right) == 0
    (l,), (r,) = read(left), read(right)
    assert float(l["steer_deg"]) < 0 and float(r["steer_deg"]) < 0  # rack to the left: both wheels steer right
    assert float(l["toe_in_deg"]) > 0 > float(r["toe_in_deg"])  # the left wheel toes in, the right out


def test_ball_joint_travel_as_in_the_paper(tmp_path):
    out = tmp_path / "b.csv"
    assert run("sedan", "--ball-joint", "--travel", "-30:30:30", "--csv", out) == 0
    rows = read(out)
    assert [float(r["dz_a_mm"]) for r in rows] == [-30.0, 0.0, 30.0]
    c = closure.solve(geo.example("sedan"), np.array([-0.03, 0.0, 0.03]), 0.0, 1.0, travel_of="ball")
    np.testing.assert_allclose([float(r["wheel_travel_mm"]) for r in rows], 1e3 * c.wheel_travel, atol=1e-8)
    assert abs(float(rows[2]["wheel_travel_mm"])) > 30  # the wheel centre moves more than the ball joint


def test_right_wheel_mirrors_the_left(tmp_path):
    left, right = tmp_path / "l.csv", tmp_path / "r.csv"
    assert run("sedan", "--travel", "20", "--rack", "10", "--csv", left) == 0
    assert run("sedan", "--travel", "20", "--rack", "-10", "--side", "right", "--csv", right) == 0
    (l,), (r,) = read(left), read(right)
    assert float(r["steer_deg"]) == pytest.approx(-float(l["steer_deg"]), abs=1e-9)
    assert float(r["camber_deg"]) == pytest.approx(float(l["camber_deg"]), abs=1e-9)


def test_unreachable_states_are_rows_with_a_reason(tmp_path):
    out = tmp_path / "f.csv"
    assert run("sedan", "--rack", "0:1500:1500", "--csv", out) == 0
    ok, bad = read(out)
    assert ok["ok"] == "1" and bad["ok"] == "0" and "tie rod" in bad["reason"] and bad["steer_deg"] == ""


@pytest.mark.parametrize("text,expect", [("5", [5.0]), ("-10:10:5", [-10, -5, 0, 5, 10]), ("0:10:4", [0, 4, 8, 10]),
                                         ("10:0:5", [10, 5, 0]), ("0:0.3:0.1", [0, 0.1, 0.2, 0.3])])
def test_ranges_include_both_ends(text, expect):
    np.testing.assert_allclose(cli.parse_range(text, "x"), expect, atol=1e-12)


@pytest.mark.parametrize("args,message", [
    (["nowhere.toml", "--csv", "x.csv"], "cannot read"),
    (["generic", "--csv", "x.csv"], "no tyre radius; pass radius= (metres), or --radius (millimetres)"),
    (["hmmwv", "--rack", "10", "--csv", "x.csv"], "give --pitman"),
    ([str(geo.resources.files("frontwheel") / "data" / "chrono" / "Sedan_DoubleWishbone.json"), "--csv", "x.csv"],
     "the tyre radius is not in a Chrono suspension file"),
    (["sedan", "--pitman", "10", "--csv", "x.csv"], "give --rack"),
])
def test_bad_input_is_a_clear_message_and_status_2(args, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert run(*args) == 2
    assert message in capsys.readouterr().err


@pytest.mark.parametrize("args,message", [(["--travel", "1:2"], "A:B:STEP"), (["--travel", "nan"], "finite"),
                                          (["--rack", "0:10:0"], "STEP must be positive"),
                                          (["--trav", "-50:50:10"], "unrecognized arguments")])
def test_bad_range_is_a_usage_error(args, message, capsys):
    with pytest.raises(SystemExit) as exc:
        run("sedan", *args, "--csv", "x.csv")
    assert exc.value.code == 2 and message in capsys.readouterr().err


def test_progress_bar_and_console_script(tmp_path):
    out = tmp_path / "p.csv"
    res = subprocess.run([sys.executable, "-m", "frontwheel", "sweep", "sedan", "--travel", "-10:10:10",
                          "--progress", "--csv", str(out)], capture_output=True, text=True, check=True)
    assert "100.0%" in res.stderr and "wrote 3 states" in res.stderr
    assert len(read(out)) == 3


def test_toml_geometry_on_the_command_line(tmp_path):
    p = tmp_path / "sedan.toml"
    geo.write_toml(geo.example("sedan"), p)
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert run(p, "--travel", "15", "--csv", a) == 0 and run("sedan", "--travel", "15", "--csv", b) == 0
    assert a.read_text() == b.read_text()
