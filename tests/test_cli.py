"""`frontwheel sweep`: every shipped data set, the CSV's columns and units, ranges, errors."""
import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
from importlib import resources
from pathlib import Path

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
    (["generic", "--csv", "x.csv"], "example 'generic': the tyre radius is not in this data set; give --radius (mm)"),
    (["hmmwv", "--rack", "10", "--csv", "x.csv"], "give --pitman"),
    ([str(resources.files("frontwheel") / "data" / "chrono" / "Sedan_DoubleWishbone.json"), "--csv", "x.csv"],
     "Sedan_DoubleWishbone.json: the tyre radius is not in this data set; give --radius (mm)"),
    (["sedan", "--pitman", "10", "--csv", "x.csv"], "give --rack"),
])
def test_bad_input_is_a_clear_message_and_status_2(args, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert run(*args) == 2
    err = capsys.readouterr().err
    assert message in err and "radius=" not in err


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


# --- the CSV's bytes ---------------------------------------------------------------------------------

# The CSV of a few commands as the command line wrote it (tests/cli_golden/NAME.csv): both sides, a Pitman geometry
# swept past its steering limit, --ball-joint for sweep and loads, states that fail with their reasons (quoted
# where a reason holds a comma), loads with and without a tyre load.
GOLDEN = Path(__file__).resolve().parent / "cli_golden"
GOLDEN_COMMANDS = {
    "sweep_sedan_right": ["sweep", "sedan", "--travel=-300:300:100", "--rack=-60:60:30", "--side", "right"],
    "sweep_hmmwv_pitman": ["sweep", "hmmwv", "--travel=-80:80:40", "--pitman=-60:60:30"],
    "sweep_sedan_ball_joint": ["sweep", "sedan", "--ball-joint", "--travel=-30:30:15", "--rack=-10:10:10"],
    "loads_sedan": ["loads", "sedan", "--travel=-80:900:245", "--rack=-20:20:20", "--fz=0:6000:3000",
                    "--fy=-3000:3000:3000", "--rolling", "40", "--wheel-weight", "242"],
    "loads_hmmwv_right_ball_joint": ["loads", "hmmwv", "--ball-joint", "--travel=-30:30:30", "--pitman=-20:20:20",
                                     "--fz", "8000", "--fy", "2000", "--side", "right"],
    "loads_sedan_unloaded": ["loads", "sedan", "--travel=-40:40:40", "--fz", "0"],
}


@pytest.mark.parametrize("name", sorted(GOLDEN_COMMANDS))
def test_the_csv_is_byte_for_byte_the_one_written_before(name, tmp_path):
    out = tmp_path / f"{name}.csv"
    assert cli.main([*GOLDEN_COMMANDS[name], "--csv", str(out)]) == 0
    want = (GOLDEN / f"{name}.csv").read_bytes()
    assert b"\r\n" in want and (name != "sweep_sedan_right" or b'"over centre: ' in want)  # (what it covers)
    assert out.read_bytes() == want


# --- the columns, standard output, a Pitman arm from a file -----------------------------------------

def test_help_lists_every_column_with_its_unit_and_sign(capsys):
    with pytest.raises(SystemExit) as exc:
        run("--help")
    assert exc.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    for name, column in cli.COLUMNS.items():
        assert f"{name} [{column.unit}]" in text if column.unit else name in text
        assert " ".join(column.doc.split()) in text
    assert "minus the usual toe-in gain" in text and "flips between the wheels" in text
    assert "kingpin offset at wheel-centre height, not on the ground" in text
    assert "metres (not mm)" in text  # the steering placement, as in Chrono's vehicle JSON


def test_toe_in_gain_is_toe_in_positive_on_both_wheels(tmp_path):
    left, right = tmp_path / "l.csv", tmp_path / "r.csv"
    assert run("sedan", "--travel", "-20:20:20", "--csv", left) == 0
    assert run("sedan", "--travel", "-20:20:20", "--side", "right", "--csv", right) == 0
    for rows, u in ((read(left), 1), (read(right), -1)):
        for r in rows:
            assert float(r["toe_in_gain_deg_per_m"]) == pytest.approx(-u * float(r["bump_steer_deg_per_m"]), abs=1e-9)
    # a symmetric car: the same toe-in gain on both wheels, bump steer of opposite signs
    for l, r in zip(read(left), read(right)):
        assert float(l["toe_in_gain_deg_per_m"]) == pytest.approx(float(r["toe_in_gain_deg_per_m"]), abs=1e-9)


def test_csv_dash_is_standard_output(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the old code made a file named '-' here
    f = tmp_path / "f.csv"
    assert run("sedan", "--travel", "-10:10:10", "--csv", f) == 0
    capsys.readouterr()
    assert run("sedan", "--travel", "-10:10:10", "--csv", "-") == 0
    out = capsys.readouterr()
    assert out.out == f.read_bytes().decode() and "to standard output" in out.err
    assert not (tmp_path / "-").exists()


def test_csv_naming_the_input_geometry_is_refused(tmp_path, capsys):
    p = tmp_path / "g.toml"
    geo.write_toml(geo.example("sedan"), p)
    before = p.read_bytes()
    for target in (p, tmp_path / "." / "g.toml"):
        assert run(p, "--csv", target) == 2
        assert "is the input file" in capsys.readouterr().err
    assert p.read_bytes() == before


CHRONO = resources.files("frontwheel") / "data" / "chrono"
HMMWV_PLACE = ["--steering-location", "1.24498,0,0.101322", "--steering-orientation", "0.98699637,0,0.16074256,0",
               "--suspension-location", "1.688965,0,0"]


def test_steering_file_attaches_a_pitman_arm_placed_as_the_vehicle_json_places_it(tmp_path, capsys):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert run(CHRONO / "HMMWV_DoubleWishboneFront.json", "--radius", "467", "--steering", CHRONO / "HMMWV_PitmanArm.json",
               *HMMWV_PLACE, "--travel", "-20:20:20", "--pitman", "-10:10:10", "--csv", a) == 0
    assert run("hmmwv", "--travel", "-20:20:20", "--pitman", "-10:10:10", "--csv", b) == 0
    assert a.read_text() == b.read_text()
    # a rack geometry steered by the file instead
    assert run("sedan", "--steering", CHRONO / "HMMWV_PitmanArm.json", "--pitman", "5", "--csv", a) == 0
    assert "pitman_deg" in read(a)[0]
    capsys.readouterr()
    # beyond the file's own "Maximum Angle" (50°): a warning, and the sweep
    assert run("hmmwv", "--pitman", "-60:60:60", "--csv", a) == 0
    err = capsys.readouterr().err
    assert "warning: --pitman reaches 60°, beyond the steering's own limit of ±50°" in err and len(read(a)) == 3
    assert run("hmmwv", "--pitman", "-50:50:50", "--csv", a) == 0
    assert "warning" not in capsys.readouterr().err


# --- hostile input: one line, status 2, no traceback, nothing written --------------------------------

def _files(tmp):
    sedan = (CHRONO / "Sedan_DoubleWishbone.json").read_text()
    assert "[0.0, 0.7700, -0.3200]" in sedan
    (tmp / "latin1.json").write_bytes(sedan.replace("Sedan", "Séd\xe0n").encode("latin-1"))
    (tmp / "utf16.json").write_bytes(sedan.encode("utf-16"))
    (tmp / "binary.json").write_bytes(bytes(range(256)) * 8)
    (tmp / "nested.json").write_text("[" * 200000 + "]" * 200000)
    (tmp / "bignum.json").write_text(re.sub(r'"Free Length":\s*0.51', '"Free Length": ' + "9" * 400, sedan))
    (tmp / "bools.json").write_text(sedan.replace("[0.0, 0.7700, -0.3200]", "[false, true, true]", 1))
    shock = sedan.index('"Shock"')  # the shock's hardpoints, which are not read (the spring's are)
    (tmp / "shock.json").write_text(sedan[:shock] + sedan[shock:].replace("[-0.04, 0.5200, 0.2300]", "[false, true, true]", 1))
    mirrored = json.loads(sedan)  # the right corner's points given as the left's
    for section in mirrored.values():
        for key, v in (section.items() if isinstance(section, dict) else ()):
            if key.startswith("Location") or key == "COM":
                section[key] = [v[0], -v[1], v[2]]
    (tmp / "mirrored.json").write_text(json.dumps(mirrored))
    (tmp / "strings.json").write_text(sedan.replace("[0.0, 0.7700, -0.3200]", '["0", "0.77", "-0.32"]', 1))
    (tmp / "camber.json").write_text(re.sub(r'"Camber Angle \(deg\)":\s*0', '"Camber Angle (deg)": 90', sedan))
    (tmp / "commas.json").write_text(sedan.replace("]", ",]", 1))
    toml = geo.to_toml(geo.example("sedan"))
    (tmp / "steering5.toml").write_text(toml.replace('[steering]\ntype = "rack"', "").replace("[points]",
                                                                                            "steering = 5\n[points]"))
    (tmp / "ro.csv").write_text("old\n")
    (tmp / "ro.csv").chmod(0o444)
    (tmp / "rodir").mkdir()
    (tmp / "rodir").chmod(0o555)
    (tmp / "adir").mkdir()
    (tmp / "g.toml").write_text(toml)


HOSTILE = [
    # output
    (["sedan", "--csv", "nodir/x.csv"], "does not exist"),
    (["sedan", "--csv", "adir"], "is a directory"),
    (["sedan", "--csv", ""], "name is empty"),
    (["sedan", "--travel", "-50:50:1", "--csv", "/dev/full"], "No space left on device"),
    (["sedan", "--csv", "ro.csv"], "read-only"),
    (["sedan", "--csv", "rodir/x.csv"], "read-only"),
    (["sedan", "--csv", "x" * 300 + ".csv"], "File name too long"),
    (["g.toml", "--csv", "g.toml"], "is the input file"),
    # ranges
    *((["sedan", *rng, "--csv", "o.csv"], "limit of 10,000,000 states") for rng in (
        ["--travel", "0:1:1e-320"], ["--travel", "-1e308:1e308:1e307"], ["--travel", "0:1e9:1"],
        ["--travel", "0:1e20:1"], ["--travel", "0:1e5:1", "--rack", "0:1e5:1"])),
    (["sedan", "--travel", "1:2", "--csv", "o.csv"], "A:B:STEP"),
    (["sedan", "--radius", "1e-297", "--csv", "o.csv"], "outside 0.1 m to 2 m"),
    (["sedan", "--radius", "1e300", "--csv", "o.csv"], "outside 0.1 m to 2 m"),
    # geometry files
    *(([f"{name}.json", "--radius", "300", "--csv", "o.csv"], f"{name}.json{message}") for name, message in (
        ("latin1", ": not a UTF-8 text"), ("utf16", ": not a UTF-8 text"), ("binary", ": not a UTF-8 text"),
        ("nested", ": not valid here: JSON nested too deeply"), ("bignum", ": not valid JSON (the number '999"),
        ("bools", ": Lower Control Arm / Location Upright (lower ball joint A): expected three"),
        ("strings", ": Lower Control Arm / Location Upright (lower ball joint A): expected three"),
        ("shock", ": Shock / Location Chassis: expected three numbers"),
        ("mirrored", ": the design pose does not assemble"),
        ("camber", ": camber_deg: 90° is beyond ±15°"), ("commas", ": not valid JSON"))),
    (["steering5.toml", "--csv", "o.csv"], "steering5.toml: steering: expected a table"),
    # the command line
    (["generic", "--csv", "o.csv"], "give --radius (mm)"),
    (["sedan", "--steering-location", "1,0,0", "--csv", "o.csv"], "give --steering PITMAN.json"),
    (["sedan", "--steering", str(CHRONO / "Sedan_DoubleWishbone.json"), "--csv", "o.csv"], "expected a Chrono PitmanArm"),
    (["hmmwv", "--steering", str(CHRONO / "HMMWV_PitmanArm.json"), "--steering-orientation", "1,1,0,0", "--csv", "o.csv"],
     "unit quaternion"),
    (["sedan", "--steering-location", "1,0", "--csv", "o.csv"], "expected 3 finite numbers"),
    (["sedan"], "the following arguments are required: --csv"),
    (["sedan", "--csv", "o.csv", "--wobble"], "unrecognized arguments"),
]


@pytest.mark.parametrize("args,message", HOSTILE, ids=[" ".join(a)[:60] for a, _ in HOSTILE])
def test_hostile_input_is_one_line_status_2_and_nothing_written(args, message, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    _files(tmp_path)
    before = set(tmp_path.rglob("*"))
    try:
        code = cli.main(["sweep", *args])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and err.endswith("\n"), err
    assert "Traceback" not in err and message in err, err
    assert set(tmp_path.rglob("*")) == before  # no output, no temporary left behind
    assert (tmp_path / "ro.csv").read_text() == "old\n"


def _cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "frontwheel", "sweep", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


def test_file_size_limit_is_one_line_and_leaves_nothing(tmp_path):
    import resource
    import signal

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (20000, 20000))

    out = tmp_path / "big.csv"
    p = _cli("sedan", "--travel", "-50:50:0.5", "--csv", out, preexec_fn=limit)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 2 and err.count("\n") == 1 and "File too large" in err and "Traceback" not in err, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM", "SIGHUP"])
def test_interrupted_sweep_exits_130_and_leaves_nothing(sig, tmp_path):
    import signal
    import time

    out = tmp_path / "big.csv"
    p = _cli("sedan", "--travel", "-100:100:0.001", "--rack", "-50:50:5", "--csv", out)
    deadline = time.monotonic() + 30
    while not list(tmp_path.glob(".frontwheel-*")) and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.02)
    time.sleep(0.1)
    p.send_signal(getattr(signal, sig))
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert err.count("\n") == 1 and "Traceback" not in err and "no output written" in err, err
    assert list(tmp_path.iterdir()) == []


def test_a_signal_whose_exception_was_lost_still_stops_the_sweep(tmp_path, monkeypatch, capsys):
    """Python drops an exception raised in a finalizer; a Ctrl-C landing in one must still stop the sweep (at the
    next chunk), exit 130 and leave nothing (it once ran a sweep to its end, past the test's timeout)."""
    import signal

    from frontwheel import closure

    real, calls = closure.solve, []

    def solve(*a, **k):
        calls.append(1)
        if len(calls) == 1:
            try:
                cli._terminate(signal.SIGINT, None)  # the handler's raise, as a finalizer would lose it
            except cli.Interrupted:
                pass
        return real(*a, **k)

    monkeypatch.setattr(closure, "solve", solve)
    monkeypatch.setattr(cli, "CHUNK", 100)
    out = tmp_path / "s.csv"
    assert cli.main(["sweep", "sedan", "--travel=-100:100:5", "--rack=-50:50:5", "--csv", str(out)]) == 130
    assert len(calls) == 1 and list(tmp_path.iterdir()) == []
    assert "interrupted (SIGINT)" in capsys.readouterr().err


def test_standard_output_that_cannot_be_written_is_one_line():
    with open("/dev/full", "w") as full:
        p = subprocess.run([sys.executable, "-m", "frontwheel", "sweep", "sedan", "--csv", "-"], stdout=full,
                           stderr=subprocess.PIPE, text=True, timeout=60)
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "No space left on device" in p.stderr, p.stderr


def test_jobs_give_the_same_csv_byte_for_byte(tmp_path, monkeypatch):
    """--jobs N splits the closure over N threads (blocks of at least closure.PARALLEL_MIN states, made
    small here so that this sweep of 41 x 21 states, 164 of them unreachable, really is split)."""
    from frontwheel import closure

    monkeypatch.setattr(closure, "PARALLEL_MIN", 50)
    outs = []
    for jobs in ("1", "2", "3"):
        out = tmp_path / f"j{jobs}.csv"
        assert cli.main(["sweep", "sedan", "--travel=-300:300:15", "--rack=-60:60:6", "--side", "right",
                         "--jobs", jobs, "--csv", str(out)]) == 0
        outs.append(out.read_bytes())
    assert outs[0] == outs[1] == outs[2]
    rows = list(csv.DictReader(outs[0].decode().splitlines()))
    assert len(rows) == 41 * 21 and sum(r["ok"] == "0" for r in rows) > 100  # with states that did not assemble


@pytest.mark.parametrize("bad", ["0", "-2", "two", "1.5"])
def test_jobs_must_be_a_positive_whole_number(bad, capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["sweep", "sedan", "--jobs", bad, "--csv", "-"])
    assert e.value.code == 2 and "--jobs" in capsys.readouterr().err


def test_a_closed_pipe_is_a_silent_exit():
    """A sweep piped into `head`: the reader goes away; as Unix tools do, the command stops without a word, its
    status 141 (128 + SIGPIPE, as a shell reports a command a closed pipe stopped)."""
    p = _cli("sedan", "--travel", "-100:100:0.01", "--csv", "-")
    assert p.stdout.readline().startswith("side,")
    p.stdout.close()
    err = p.stderr.read()
    assert p.wait(timeout=60) == 141 and err == "", err


def _closing(fd):
    def close():
        os.close(fd)
    return close


def test_a_closed_standard_output_is_one_line_and_status_2(tmp_path):
    p = subprocess.run([sys.executable, "-m", "frontwheel", "sweep", "sedan", "--csv", "-"], stderr=subprocess.PIPE,
                       text=True, timeout=60, preexec_fn=_closing(1))
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "Traceback" not in p.stderr, p.stderr
    assert "cannot write standard output: it is closed" in p.stderr


@pytest.mark.parametrize("args,status", [(["--travel", "-10:10:10"], 0), (["--travel", "1:2"], 2), (["--rack", "9"], 2)])
def test_a_closed_standard_error_puts_nothing_on_standard_output_but_the_csv(args, status, tmp_path):
    """Messages are for standard error; with it closed they are dropped, never written into the CSV."""
    p = subprocess.run([sys.executable, "-m", "frontwheel", "sweep", "hmmwv" if "--rack" in args else "sedan", *args,
                        "--csv", "-"], stdout=subprocess.PIPE, text=True, timeout=60, preexec_fn=_closing(2))
    assert p.returncode == status
    rows = list(csv.reader(p.stdout.splitlines()))
    assert (len(rows) == 4 and rows[0][0] == "side" and all(r[0] == "L" for r in rows[1:])) if status == 0 else \
        p.stdout == "", p.stdout


@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM", "SIGHUP"])
def test_a_sweep_to_standard_output_interrupted_says_its_csv_is_incomplete(sig):
    """Standard output cannot be taken back: rows went out before the signal, and the message says the CSV there
    is incomplete (it said 'no output written')."""
    import signal

    p = _cli("sedan", "--travel", "-100:100:0.001", "--rack", "-50:50:5", "--csv", "-")
    assert p.stdout.readline().startswith("side,") and p.stdout.readline().startswith("L,")
    p.send_signal(getattr(signal, sig))
    out, err = p.communicate(timeout=60)
    assert p.returncode == 130 and err.count("\n") == 1 and "Traceback" not in err, err
    assert "stopped; the CSV on standard output is incomplete" in err and "no output written" not in err, err


# A signal that lands while the command starts (its imports take about 0.15 s): sent by the process to itself
# when a module is first looked for, from a sitecustomize on PYTHONPATH (so the test does not race the clock).
_SIGNAL_AT_IMPORT = """
import os, signal, sys

class _SignalAt:
    def find_spec(self, name, path=None, target=None):
        if name == os.environ["FW_SIGNAL_AT"]:
            sys.meta_path.remove(self)
            os.kill(os.getpid(), getattr(signal, os.environ["FW_SIGNAL"]))
        return None

sys.meta_path.insert(0, _SignalAt())
"""


@pytest.mark.parametrize("entry", ["python -m frontwheel", "console script"])
@pytest.mark.parametrize("at", ["numpy", "frontwheel._ufuncs", "argparse", "frontwheel.closure"])
@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM"])
def test_a_signal_while_the_command_starts_is_a_clean_exit_130(entry, at, sig, tmp_path):
    """Ctrl-C in the first 0.15 s landed in the imports, before main() set its handlers: an ImportError traceback
    (NumPy's C import turns the KeyboardInterrupt into one), status 1.  Now the same one line and status 130 as
    later, from both entry points."""
    (tmp_path / "sitecustomize.py").write_text(_SIGNAL_AT_IMPORT)
    # (prepended: a PYTHONPATH already set names the build under test, as .ci/dispatch's do)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, (str(tmp_path), os.environ.get("PYTHONPATH")))),
               FW_SIGNAL_AT=at, FW_SIGNAL=sig)
    script = os.path.join(os.path.dirname(sys.executable), "frontwheel")
    if entry == "console script" and not os.path.isfile(script):
        pytest.skip(f"no console script at {script}")
    cmd = [sys.executable, "-m", "frontwheel"] if entry.startswith("python") else [script]
    out = tmp_path / "out" / "x.csv"
    out.parent.mkdir()
    p = subprocess.run(cmd + ["sweep", "sedan", "--csv", str(out)], env=env, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 130, p.stderr
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr and "no output written" in p.stderr, p.stderr
    assert list(out.parent.iterdir()) == []


def _default_signals():
    """In a child, before it runs: SIGINT, SIGTERM and SIGHUP as a terminal's shell leaves them (a background job
    of a non-interactive shell, as CI may run the tests, starts with SIGINT ignored, and Python then keeps it so)."""
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, signal.SIG_DFL)


@pytest.mark.parametrize("how", ["-c", "-m"])
def test_importing_the_package_leaves_the_signals_alone(how, tmp_path):
    """Only the command line's process holds its signals while it starts; a program importing frontwheel keeps its
    own: Python's defaults, as a program that does not import it has them, run as -c or as python -m of another
    module."""
    show = ("import signal\n"
            "print(signal.getsignal(signal.SIGINT) is signal.default_int_handler, "
            "signal.getsignal(signal.SIGTERM) == signal.SIG_DFL, signal.getsignal(signal.SIGHUP) == signal.SIG_DFL)\n")
    out = []
    for code in (show, "import frontwheel, frontwheel.cli\n" + show):
        (tmp_path / "prog.py").write_text(code)
        cmd = [sys.executable, "-c", code] if how == "-c" else [sys.executable, "-m", "prog"]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=60, check=True, cwd=tmp_path,
                           preexec_fn=_default_signals, env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
        out.append(p.stdout.split())
    assert out[0] == ["True"] * 3, out[0]
    assert out[1] == out[0], out


@pytest.mark.parametrize("text", ["1_0", "1_000:2_000:1_0", "\uff15", "\u0663", " 5", "5 ", "0x10", "1e", "--5"])
def test_a_range_is_written_in_plain_decimal(text):
    """Python's float() reads '1_0' as 10 (and full-width or Arabic-Indic digits, surrounding blanks): a typo
    read as another number.  Ranges take plain decimal numbers only."""
    with pytest.raises(Exception, match="expected A:B:STEP or a number"):
        cli.parse_range(text, "--travel")


@pytest.mark.parametrize("option,value", [("--radius", "3_30"), ("--jobs", "1_0"), ("--steering-location", "1_0,0,0"),
                                          ("--travel", "1_0")])
def test_every_number_on_the_command_line_is_plain_decimal(option, value, capsys, tmp_path):
    args = ["sweep", "sedan", option, value, "--csv", str(tmp_path / "x.csv")]
    if option == "--steering-location":
        args += ["--steering", str(CHRONO / "HMMWV_PitmanArm.json")]
    with pytest.raises(SystemExit) as exc:
        cli.main(args)
    assert exc.value.code == 2 and option in capsys.readouterr().err


@pytest.mark.parametrize("option", ["--rolling", "--wheel-weight"])
def test_a_load_option_is_plain_decimal(option, capsys, tmp_path):
    with pytest.raises(SystemExit) as exc:
        cli.main(["loads", "sedan", "--fz", "3000", option, "1_0", "--csv", str(tmp_path / "x.csv")])
    assert exc.value.code == 2 and option in capsys.readouterr().err
