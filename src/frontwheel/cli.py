"""``frontwheel sweep`` and ``frontwheel loads``: a geometry swept through wheel travel and steering (and, for
the loads, the tyre's vertical and lateral force), one CSV row per state.

    frontwheel sweep GEOMETRY [--travel A:B:STEP] [--rack A:B:STEP | --pitman A:B:STEP]
                     [--radius R] [--side left|right] [--ball-joint]
                     [--steering PITMAN.json [--steering-location X,Y,Z] [--steering-orientation W,X,Y,Z]
                      [--suspension-location X,Y,Z]] [--jobs N] --csv OUT
    frontwheel loads GEOMETRY [the same options] [--fz A:B:STEP] [--fy A:B:STEP] [--rolling N]
                     [--wheel-weight N] --csv OUT
    frontwheel modes GEOMETRY [--speed 0] [--steering held|compliant] [--body fixed] [--side left|right]
                     [--fz N] [--wheel-mass KG] [--spring-rate N/M] [--damping NS/M] [--tyre-rate N/M]
                     [--tie-rod-rate N/M] [--radius R] --csv OUT

GEOMETRY is a ``.toml`` file (the project's format), a Chrono ``DoubleWishbone`` ``.json`` file, or
a shipped example (sedan, generic, hmmwv).  Lengths on the command line are millimetres (except the
steering placement, in metres as in Chrono's vehicle JSON), the Pitman arm's angle degrees;
forces are newtons; ``A:B:STEP`` runs from A to B inclusive, a single value is allowed, and several ranges
make a grid (travel varies slowest, then steering, fz, fy).  A sweep has at most 10,000,000 states
(MAX_STATES).

``loads`` solves each state's linkage (as ``sweep``) and then the balances (49)-(62) for the force in every
member (``frontwheel.loads``), the wheel at rest with the road's forces at its contact centre: fz the
vertical load, fy the cornering force (left positive on either wheel), --rolling the rolling resistance.
The wheel turns freely on its bearing: the road force's moment about its spin axis (large on a steered
wheel: see frontwheel.loads.spindle_loads) is the wheel's, and no member carries it.

Bad input (a geometry, a range, an output it cannot write) is one line on standard error and exit
status 2; an interrupted sweep (Ctrl-C, SIGTERM, SIGHUP) exits 130; a pipe its reader closed (``| head``)
stops it without a word, status 141 (128 + SIGPIPE, as the Unix tools).  Either way nothing is left at OUT:
the CSV is written to a temporary file beside it and renamed only when complete.  Standard output (``--csv
-``), a device or a pipe is written as it goes: what went out stays out, and the message says the CSV there
is incomplete.
"""
from __future__ import annotations

import argparse
import dataclasses
import errno
import math
import os
import re
import signal
import sys
import tempfile
import textwrap
from dataclasses import dataclass

import numpy as np

from frontwheel import _startup, closure
from frontwheel._csvfmt import format_rows
from frontwheel.geometry import EXAMPLES, GeometryError, MissingRadius, pitman_from_chrono
from frontwheel.io import load as load_hardpoints
from frontwheel.model import Corner

PROG = "frontwheel sweep"  # the command's name in its messages (main sets it to the subcommand's)
MAX_STATES = 10_000_000  # states in one sweep: beyond this a sweep is a mistake, not a question
CLOSED_PIPE = 128 + 13  # the status on a closed pipe (128 + SIGPIPE, as a shell reports a command a closed pipe stopped)
DEG = 180 / math.pi

# --- the columns ---------------------------------------------------------------------------------------
#
# A column of the CSV: its unit, what it is and its sign, and how its value comes from a block of solved states
# (one of the value kinds below: a field of the closure or the loads times a factor, a vector field's magnitude,
# an input as given, ...); its ``kind`` is the cell's for the formatter (frontwheel._csvfmt: "g" a number, "d" an
# integer, "s" text).  `sweep` writes COLUMNS, `loads` LOAD_COLUMNS; a column with ``only`` is written for a
# Pitman linkage ("pitman") or with --ball-joint ("ball_joint") alone.


@dataclass(frozen=True)
class Block:
    """A chunk of the grid's states, solved: the closure (and for `loads` the loads), the command's inputs as given
    (travel and steering as on the command line, in mm or degrees; fz, fy in N), the steering in the solve's units,
    and what the command was asked."""

    corner: Corner
    closure: object
    loads: object
    inputs: dict
    steering: np.ndarray
    side: float
    ball_joint: bool

    def result(self, of):
        return self.closure if of == "closure" else self.loads


@dataclass(frozen=True)
class Field:
    """A field of the closure's result or the loads' (``of``), times ``factor`` (1e3 for mm, DEG for degrees);
    with ``kind="d"`` a whole number (a count, or a flag as 1 or 0), as it is."""

    name: str
    factor: float = 1.0
    of: str = "closure"
    kind: str = "g"

    def values(self, block):
        value = block.result(self.of)[self.name]
        if self.kind == "d":
            return np.asarray(value, dtype=np.int64)
        return np.asarray(value, dtype=np.float64) * self.factor


@dataclass(frozen=True)
class Magnitude:
    """The length of a vector field of the loads (a force's resultant)."""

    kind = "g"

    name: str
    of: str = "loads"

    def values(self, block):
        return np.linalg.norm(block.result(self.of)[self.name], axis=-1)


@dataclass(frozen=True)
class Input:
    """One of the command's inputs as given: "steering" (the --rack or --pitman value), "fz", "fy"."""

    kind = "g"

    name: str

    def values(self, block):
        return block.inputs[self.name]


@dataclass(frozen=True)
class Travel:
    """A travel: the --travel input as given where it is this one (the wheel centre's, or with --ball-joint the
    lower ball joint's: ``ball_joint``), which the closure meets within 1e-9 mm; else the closure's field, times
    ``factor``, as solved."""

    kind = "g"

    name: str
    factor: float
    ball_joint: bool

    def values(self, block):
        return block.inputs["travel"] if block.ball_joint == self.ball_joint else Field(self.name, self.factor).values(block)


@dataclass(frozen=True)
class Rack:
    """The rack's travel in mm: the --rack input as given; for a Pitman linkage, the steering link's along body y
    at the arm's angle."""

    kind = "g"

    def values(self, block):
        if block.corner.pitman:
            return 1e3 * block.corner.steering.link_translation(block.steering)[..., 1]
        return block.inputs["steering"]


@dataclass(frozen=True)
class Side:
    """The wheel, L or R (--side)."""

    kind = "s"

    def values(self, block):
        return "L" if block.side > 0 else "R"  # (the text of every row)


@dataclass(frozen=True)
class Reason:
    """Why a state is not ok: the closure's reason where it did not assemble, else the loads' (if any)."""

    kind = "s"

    def values(self, block):
        c = block.closure
        if block.loads is None:
            return list(np.asarray(c.reason).tolist())
        return [rc if not ok else rl for rc, ok, rl in zip(np.asarray(c.reason).tolist(), np.asarray(c.ok).tolist(),
                                                          np.asarray(block.loads.reason).tolist())]


@dataclass(frozen=True)
class Column:
    unit: str
    doc: str  # what it is and its sign
    value: object  # how it comes from a block: Field, Magnitude, Input, Travel, Rack, Side or Reason
    only: str | None = None  # written only for a Pitman linkage ("pitman") or with --ball-joint ("ball_joint")

    def written(self, pitman: bool, ball_joint: bool) -> bool:
        return self.only is None or (self.only == "pitman" and pitman) or (self.only == "ball_joint" and ball_joint)


# `frontwheel sweep`: column -> Column
COLUMNS = {
    "side": Column("", "L or R: the wheel (--side)", Side()),
    "wheel_travel_mm": Column("mm", "wheel centre's vertical travel from the design pose, + = bump (up)",
                              Travel("wheel_travel", 1e3, ball_joint=False)),
    "dz_a_mm": Column("mm", "lower ball joint's vertical displacement Δz_a (the paper's stroke), + = up",
                      Travel("ball_joint_dz", 1e3, ball_joint=True)),
    "rack_mm": Column("mm", "inner tie-rod joint's travel along body y, + = to the vehicle's left (for a Pitman "
                      "linkage: the steering link's)", Rack()),
    "pitman_deg": Column("deg", "Pitman arm angle α_P about its axis, right-hand rule (Pitman linkages only)",
                         Input("steering"), only="pitman"),
    "steer_deg": Column("deg", "steer angle α of the paper, + = front of the wheel to the vehicle's left, on both "
                        "wheels", Field("alpha", DEG)),
    "toe_in_deg": Column("deg", "toe-in of this wheel, + = front of the wheel inward (= -steer_deg on the left wheel, "
                         "+steer_deg on the right)", Field("toe_in", DEG)),
    "camber_deg": Column("deg", "camber σ of the paper, + = top of the wheel outward, against the body",
                         Field("camber", DEG)),
    "caster_deg": Column("deg", "caster γ, + = kingpin top rearward", Field("caster", DEG)),
    "kpi_deg": Column("deg", "kingpin inclination λ, + = kingpin top inward", Field("kpi", DEG)),
    "kingpin_rotation_deg": Column("deg", "kingpin rotation angle α_K of the paper (10), from its design value, + = "
                                   "left", Field("alpha_K_from_design", DEG)),
    "scrub_mm": Column("mm", "scrub radius, on the ground: contact centre outboard of where the kingpin axis meets the "
                       "ground, along the wheel's lateral axis; + = positive scrub", Field("scrub_radius", 1e3)),
    "trail_mm": Column("mm", "mechanical trail, on the ground: kingpin axis at the ground ahead of the contact centre "
                       "along the wheel's heading; + = positive trail", Field("trail", 1e3)),
    "kingpin_offset_mm": Column("mm", "kingpin offset at wheel-centre height, not on the ground (that is scrub_mm): "
                                "the wheel centre's horizontal distance outboard of the kingpin axis, where the axis "
                                "passes the wheel centre's height, along the wheel's lateral axis; + = wheel centre "
                                "outboard", Field("kingpin_offset", 1e3)),
    "spring_length_mm": Column("mm", "spring length l_S = |PQ| (20)", Field("spring_length", 1e3)),
    "motion_ratio": Column("1", "spring compression per wheel travel, -dl_S/d(travel)", Field("motion_ratio")),
    "camber_gain_deg_per_m": Column("deg/m", "dσ/d(travel), + = top outward with bump", Field("camber_gain", DEG)),
    "bump_steer_deg_per_m": Column("deg/m", "dα/d(travel): the steer angle's change with bump, + = to the vehicle's "
                                   "left on both wheels.  On the left wheel this is minus the usual toe-in gain, on "
                                   "the right wheel plus it, so for a symmetric car its sign flips between the "
                                   "wheels; for the toe-in form see toe_in_gain_deg_per_m", Field("bump_steer", DEG)),
    "toe_in_gain_deg_per_m": Column("deg/m", "d(toe-in)/d(travel), + = the wheel toes in with bump, on both wheels "
                                    "(= -bump_steer on the left wheel, +bump_steer on the right)",
                                    Field("toe_in_gain", DEG)),
    "theta_oa_deg": Column("deg", "lower arm angle θ_oa (2), (16)", Field("theta_oa", DEG)),
    "theta_bc_deg": Column("deg", "upper arm angle θ_bc (3), (17)", Field("theta_bc", DEG)),
    "ok": Column("", "1 if the state assembled, 0 if not (its other values are then empty)", Field("ok", kind="d")),
    "reason": Column("", "why not, with the offending constraint's value; empty if ok", Reason()),
}
CHUNK = 1 << 16  # states solved at a time


def _loads(name, doc, unit="N"):
    return Column(unit, doc, Field(name, of="loads"))


# `frontwheel loads`: column -> Column; the state's inputs first (Δz_a only with --ball-joint, the input then; the
# wheel centre's travel then as solved)
LOAD_COLUMNS = {
    **{c: COLUMNS[c] for c in ("side", "wheel_travel_mm")},
    "dz_a_mm": dataclasses.replace(COLUMNS["dz_a_mm"], only="ball_joint"),
    **{c: COLUMNS[c] for c in ("rack_mm", "pitman_deg")},
    "fz_N": Column("N", "the road's vertical force on the tyre (the tyre load), at the contact centre", Input("fz")),
    "fy_N": Column("N", "the cornering force at the contact centre, along the road across the travel (body y, "
                   "whatever the steer), + = to the vehicle's left on either wheel", Input("fy")),
    "X_L_N": _loads("X_L", "lower ball joint A: the lower arm's force on the upright along x_L (the arm's pivot axis, "
                    "forward)"),
    "Y_L_N": _loads("Y_L", "the same along y_L (along the arm, pivot -> A: + pushes the upright outward)"),
    "Z_L_N": _loads("Z_L", "the same along z_L (normal to the arm and its axis, up for a level arm)"),
    "X_U_N": _loads("X_U", "upper ball joint B: the upper arm's force on the upright along x_U (its pivot axis)"),
    "Y_U_N": _loads("Y_U", "the same along y_U (along the arm, pivot -> B); the upper arm carries no z_U force"),
    "tie_rod_N": _loads("F_I", "tie-rod force, + = tension (pulls the knuckle arm towards the inner joint)"),
    "spring_N": _loads("F_S", "spring force (66), + = compression (pushes the lower arm away from the body)"),
    "lower_pivot_x_N": _loads("X_L_p", "the body's force on the lower arm at its pivot axis, along x_L"),
    "lower_pivot_y_N": _loads("Y_L_p", "the same along y_L"),
    "lower_pivot_z_N": _loads("Z_L_p", "the same along z_L"),
    "lower_pivot_Mz_Nm": _loads("M_L_p", "the body's constraint moment on the lower arm about z_L (the paper's M'_L), "
                                "in the side's own axes (x forward, y outward, z up)", "N m"),
    "lower_pivot_My_Nm": _loads("M_Ly_p", "the same about y_L (not in the paper: zero with the spring seat on the "
                                "line from the pivot to A)", "N m"),
    "upper_pivot_x_N": _loads("X_U_p", "the body's force on the upper arm at its pivot axis, along x_U"),
    "upper_pivot_y_N": _loads("Y_U_p", "the same along y_U"),
    "upper_pivot_Mz_Nm": _loads("M_U", "the body's constraint moment on the upper arm about z_U, own axes", "N m"),
    "lower_ball_joint_N": Column("N", "magnitude of the force in the lower ball joint", Magnitude("lower_ball_joint")),
    "upper_ball_joint_N": Column("N", "magnitude of the force in the upper ball joint", Magnitude("upper_ball_joint")),
    "lower_pivot_N": Column("N", "magnitude of the force at the lower arm's pivot axis", Magnitude("lower_pivot")),
    "upper_pivot_N": Column("N", "magnitude of the force at the upper arm's pivot axis", Magnitude("upper_pivot")),
    "rank": Column("", "rank of the 15 x 15 system of (49)-(62) at the state (15: every member force determined)",
                   Field("rank", of="loads", kind="d")),
    "ok": Column("", "1 if the state assembled and every member force is determined, 0 if not (the undetermined "
                 "values are then empty)", Field("ok", of="loads", kind="d")),
    "reason": Column("", "why not; empty if ok", Reason()),
}


def columns_help(columns=COLUMNS) -> str:
    """The --help epilog: every column, its unit and sign convention."""
    lines = ["output columns, one row per state (units in brackets):"]
    for name, column in columns.items():
        lines.append(f"  {name}" + (f" [{column.unit}]" if column.unit else ""))
        lines.append(textwrap.fill(column.doc, 96, initial_indent=" " * 6, subsequent_indent=" " * 6))
    return "\n".join(lines)


def _say(text):
    """One line on standard error; none if it is closed (never into the CSV on standard output)."""
    if sys.stderr is None:
        return
    try:
        sys.stderr.write(text + "\n")
        sys.stderr.flush()
    except (OSError, ValueError):
        pass


class UsageError(Exception):
    """Bad input to the command: one line on standard error, exit status 2."""


class Interrupted(BaseException):
    """SIGINT, SIGTERM or SIGHUP (its number the first argument), raised where the sweep is, so that it cleans up."""


# A number on the command line: plain decimal (Python's float() would also read "1_0" as 10, full-width and other
# scripts' digits, and blanks around it: a typo read as another number); inf and nan are read, to be refused as
# not finite where they are
_NUMBER = re.compile(r"[+-]?(?:(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|inf|infinity|nan)", re.I | re.A)


def number(text: str) -> float:
    """A plain decimal number (ValueError otherwise)."""
    if not _NUMBER.fullmatch(text):
        raise ValueError(f"not a plain decimal number: {text!r}")
    return float(text)


def _option_number(option):
    def read(text):
        try:
            return number(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{option}: expected a number, got {text!r}") from None
    return read


def parse_range(text: str, what: str) -> np.ndarray:
    """``A:B:STEP`` (A to B inclusive) or a single value, plain decimal numbers; at most MAX_STATES values."""
    parts = text.split(":")
    try:
        values = [number(p) for p in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what}: expected A:B:STEP or a number, got {text!r}") from None
    if len(values) not in (1, 3):
        raise argparse.ArgumentTypeError(f"{what}: expected A:B:STEP or a number, got {text!r}")
    if not all(map(math.isfinite, values)):
        raise argparse.ArgumentTypeError(f"{what}: the values must be finite, got {text!r}")
    if len(values) == 1:
        return np.array(values)
    a, b, step = values
    if step <= 0:
        raise argparse.ArgumentTypeError(f"{what}: STEP must be positive, got {text!r}")
    span = abs(b - a)
    count = span / step  # inf for a span or a STEP beyond what a double holds
    if not math.isfinite(count) or count + 1 > MAX_STATES:
        size = f"{count + 1:.3g}" if math.isfinite(count) else "more"
        raise argparse.ArgumentTypeError(f"{what}: {text} gives {size} values, more than the limit of "
                                         f"{MAX_STATES:,} states in one sweep")
    n = math.floor((span + 1e-9 * step) / step)
    out = a + math.copysign(step, b - a) * np.arange(n + 1)
    if abs(out[-1] - b) > 1e-9 * step:
        out = np.append(out, b)  # B is always included
    return out


def parse_vector(text: str, what: str, n: int) -> tuple:
    """``X,Y,Z`` (n numbers, comma-separated)."""
    try:
        values = tuple(number(p) for p in text.split(","))
    except ValueError:
        values = ()
    if len(values) != n or not all(map(math.isfinite, values)):
        raise argparse.ArgumentTypeError(f"{what}: expected {n} finite numbers separated by commas, got {text!r}")
    return values


class Progress:
    def __init__(self, total, stream, enabled):
        self.total, self.stream, self.enabled, self.done = total, stream, enabled and stream is not None, 0

    def update(self, n):
        self.done += n
        if self.enabled:
            frac = self.done / self.total
            bar = "#" * int(30 * frac)
            self.stream.write(f"\r  solving [{bar:<30s}] {100 * frac:5.1f}%  {self.done}/{self.total} states")
            self.stream.flush()

    def close(self):
        if self.enabled:
            self.stream.write("\n")


def _is_terminal(stream) -> bool:
    try:
        return stream is not None and stream.isatty()
    except (OSError, ValueError):
        return False


# --- the output file ---------------------------------------------------------------------------------


class Output:
    """``--csv OUT``: ``-`` is standard output; a regular file is written to a temporary file in its
    directory and renamed over OUT only by :meth:`commit`, so that an interrupted or failed sweep
    leaves nothing at OUT (and no temporary); a device or pipe (``/dev/null``) is written directly."""

    def __init__(self, target: str, inputs=()):
        self.target, self.tmp, self.file = target, None, None
        self.direct = True  # written as it goes (standard output, a device or a pipe): what went out stays out
        if target == "-":
            self.file, self.name = sys.stdout, "standard output"
            if sys.stdout is None:  # (started with it closed)
                raise UsageError("cannot write standard output: it is closed (give --csv a file)")
            return
        self.name = target
        if target == "":
            raise UsageError("--csv: the output file name is empty (give a file, or - for standard output)")
        try:
            st = os.stat(target)
        except FileNotFoundError:
            st = None
        except OSError as exc:  # a name too long, a file where a directory should be, ...
            raise UsageError(f"cannot write {target}: {exc.strerror}") from None
        for given in inputs:
            try:
                if st is not None and os.path.samefile(target, given):
                    raise UsageError(f"--csv {target} is the input file {given}: refusing to overwrite it")
            except OSError:
                pass
        if st is not None and os.path.stat.S_ISDIR(st.st_mode):
            raise UsageError(f"cannot write {target}: it is a directory")
        if st is not None and not os.path.stat.S_ISREG(st.st_mode):
            try:  # a device or a pipe: nothing to rename over
                self.file = open(target, "w", newline="", encoding="utf-8")
            except OSError as exc:
                raise UsageError(f"cannot write {target}: {exc.strerror}") from None
            return
        directory = os.path.dirname(target) or "."
        if not os.path.isdir(directory):
            raise UsageError(f"cannot write {target}: the directory {directory} does not exist")
        # read-only by its permission bits, honoured even for root (who may write it anyway)
        if st is not None and (not os.access(target, os.W_OK) or not st.st_mode & 0o222):
            raise UsageError(f"cannot write {target}: the file is read-only")
        if not os.access(directory, os.W_OK) or not os.stat(directory).st_mode & 0o222:
            raise UsageError(f"cannot write {target}: the directory {directory} is read-only")
        self.direct = False
        try:
            fd, self.tmp = tempfile.mkstemp(prefix=".frontwheel-", suffix=".csv.tmp", dir=directory)
        except OSError as exc:
            raise UsageError(f"cannot write {target}: {exc.strerror}") from None
        umask = os.umask(0o022)
        os.umask(umask)
        os.fchmod(fd, st.st_mode & 0o7777 if st is not None else 0o666 & ~umask)
        self.file = os.fdopen(fd, "w", newline="", encoding="utf-8")

    def commit(self):
        self.file.flush()
        if self.tmp is None:
            if self.file is not sys.stdout:
                self.file.close()
            return
        os.fsync(self.file.fileno())
        self.file.close()
        os.replace(self.tmp, self.target)
        self.tmp = None

    def discard(self):
        """Leave nothing behind: close and remove the temporary (standard output cannot be unwritten)."""
        if self.file is not None and self.file is not sys.stdout:
            try:
                self.file.close()
            except OSError:
                pass
        if self.tmp is not None:
            try:
                os.unlink(self.tmp)
            except OSError:
                pass
            self.tmp = None


MODE_COLUMNS = ("speed_mps", "mode", "frequency_hz", "damping_ratio", "dominant")


def modes_command(args) -> int:
    """The linear model's modes at the static corner (frontwheel.motion): one row per mode, in order of frequency."""
    from frontwheel import motion

    if np.any(args.speed != 0.0):
        raise UsageError("--speed: the equations of motion have no travel speed yet (the body fixed, the wheel at "
                         "rest on the road): only 0")
    if args.body != "fixed":
        raise UsageError("--body: only 'fixed' (the body model is not built yet)")
    try:
        g = load_hardpoints(args.geometry, None if args.radius is None else args.radius / 1e3)
        corner = Corner(g)
    except MissingRadius as exc:
        raise UsageError(f"{exc.args[1]}: the tyre radius is not in this data set; give --radius (mm)") from None
    given = {"wheel_mass": args.wheel_mass, "spring_rate": args.spring_rate, "damping": args.damping,
             "tyre_rate": args.tyre_rate, "tie_rod_rate": args.tie_rod_rate}
    try:
        params = motion.Parameters(**{k: v for k, v in given.items() if v is not None})
        ws = motion.WheelSystem(corner, args.steering, parameters=params, side=args.side)
        fz = _default_tyre_load(ws) if args.fz is None else args.fz
        if not (math.isfinite(fz) and fz > 0):
            raise UsageError(f"--fz: the tyre load must be a positive number of newtons, not {fz:g}")
        modes = ws.linearise(ws.static(fz)).modes()
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    n = len(modes.dominant)
    columns = [np.zeros(n), np.arange(1, n + 1), modes.frequency_hz, modes.damping_ratio, list(modes.dominant)]
    out = Output(args.csv, (args.geometry,))
    try:
        out.file.write(",".join(MODE_COLUMNS) + "\r\n")
        out.file.write(format_rows(columns, "gdggs"))
        out.commit()
    except BaseException:
        out.discard()
        raise
    return 0


# The static tyre load by default: the weight of a quarter of Chrono's Sedan, its sprung quarter (312.5 kg) and the
# wheel (the reference corner's, reference/mujoco_corner.py SEDAN_QUARTER)
QUARTER_MASS = 312.5


def _default_tyre_load(ws) -> float:
    """(QUARTER_MASS + the wheel's mass) g [N]."""
    return (QUARTER_MASS + ws.parameters.wheel_mass) * ws.parameters.gravity


def _corner(args) -> Corner:
    """The corner the command solves, built once: the geometry read (and steered by --steering), a Corner of it
    (which must assemble at its design pose: a GeometryError naming the files if not)."""
    g = load_hardpoints(args.geometry, None if args.radius is None else args.radius / 1e3)
    where = args.geometry
    placement = (args.steering_location, args.steering_orientation, args.suspension_location)
    if args.steering is None:
        if any(v is not None for v in placement):
            raise UsageError("--steering-location, --steering-orientation and --suspension-location place a "
                             "--steering file: give --steering PITMAN.json")
    else:
        st = pitman_from_chrono(args.steering, steering_location=args.steering_location or (0.0, 0.0, 0.0),
                                steering_orientation=args.steering_orientation or (1.0, 0.0, 0.0, 0.0),
                                suspension_location=args.suspension_location or (0.0, 0.0, 0.0))
        where = f"{args.geometry} with --steering {args.steering}"
        try:
            g = dataclasses.replace(g, steering=st)
        except GeometryError as exc:
            raise GeometryError(f"{where}: {exc}") from None
    try:
        return Corner(g)
    except GeometryError as exc:
        raise GeometryError(f"{where}: {exc}") from None


def _prepare(args):
    """The corner, whether it steers with a Pitman arm, and the travel and steering ranges."""
    try:
        corner = _corner(args)
    except MissingRadius as exc:
        raise UsageError(f"{exc.args[1]}: the tyre radius is not in this data set; give --radius (mm)") from None
    pitman = corner.pitman
    if pitman and args.rack is not None:
        raise UsageError("this geometry steers with a Pitman arm: give --pitman (degrees), not --rack")
    if not pitman and args.pitman is not None:
        raise UsageError("this geometry has rack steering: give --rack (mm), not --pitman "
                         "(or attach a Pitman arm with --steering)")
    travel = args.travel if args.travel is not None else np.array([0.0])
    steer = (args.pitman if pitman else args.rack)
    steer = steer if steer is not None else np.array([0.0])
    ranges = [travel, steer] + [getattr(args, n) for n in ("fz", "fy") if getattr(args, n, None) is not None]
    size = math.prod(r.size for r in ranges)
    if size > MAX_STATES:
        raise UsageError(f"the grid has {' x '.join(f'{r.size:,}' for r in ranges)} = {size:,} states, "
                         f"more than the limit of {MAX_STATES:,} states in one sweep")
    if pitman and corner.steering.max_angle_deg is not None and np.max(np.abs(steer)) > corner.steering.max_angle_deg:
        _say(f"{PROG}: warning: --pitman reaches {np.max(np.abs(steer)):g}°, beyond the steering's own limit of "
              f"±{corner.steering.max_angle_deg:g}° (its 'Maximum Angle'); sweeping anyway")
    return corner, pitman, travel, steer


def sweep(args) -> int:
    corner, pitman, travel, steer = _prepare(args)
    return _run(args, corner, lambda f: _write(COLUMNS, corner, args, pitman, (travel, steer), f))


def loads_command(args) -> int:
    from frontwheel import loads

    corner, pitman, travel, steer = _prepare(args)
    try:  # the API's own rule on the road's forces, in the options' names (and finite, as every number here)
        loads.check_road_forces(fz=args.fz, rolling=args.rolling, wheel_weight=args.wheel_weight, finite=True,
                                names={"fz": "--fz", "rolling": "--rolling", "wheel_weight": "--wheel-weight"})
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if args.fz is None:
        args.fz = np.array([0.0])
        _say(f"{PROG}: warning: no --fz: the tyre carries no load (fz = 0 N), so the members carry only what --fy, "
              f"--rolling and --wheel-weight give them; give --fz N for the tyre's load")
    return _run(args, corner, lambda f: _write(LOAD_COLUMNS, corner, args, pitman, (travel, steer, args.fz, args.fy), f))


def _run(args, corner, write) -> int:
    inputs = [x for x in (args.geometry, args.steering) if x is not None and x not in EXAMPLES]
    out = Output(args.csv, inputs)
    try:
        failed, total = write(out.file)
        out.commit()
    except OSError as exc:
        out.discard()
        if isinstance(exc, BrokenPipeError) or exc.errno == errno.EPIPE:  # the reader went away (`| head`)
            if out.file is sys.stdout:
                _silence_stdout()
            return CLOSED_PIPE
        if out.file is sys.stdout:
            raise UsageError(f"cannot write standard output: {exc.strerror or exc}; the CSV there is incomplete"
                             ) from None
        raise UsageError(f"cannot write {out.name}: {exc.strerror or exc}; nothing written to {out.name}") from None
    except BaseException as exc:
        out.discard()
        if out.direct and isinstance(exc, (KeyboardInterrupt, Interrupted)):
            exc.incomplete = out.name  # (for main's message)
        raise
    _say(f"{PROG}: wrote {total} states of {corner.name!r} to {out.name}"
          + (f"; {failed} {'did not assemble' if args.command == 'sweep' else 'have no (or not every) member force'}"
             " (see the reason column)" if failed else ""))
    return 0


def _silence_stdout():
    """After a broken pipe, stop Python's final flush of standard output from complaining."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _write(columns, corner, args, pitman, grid, f):
    """The CSV of the command's grid of states (travel varies slowest, then steering, fz, fy), ``columns``
    (COLUMNS or LOAD_COLUMNS: with LOAD_COLUMNS the loads are solved too), a chunk of CHUNK states at a time;
    returns the states that are not ok and all of them."""
    loads = None
    if columns is LOAD_COLUMNS:
        from frontwheel import loads
    mesh = [a.ravel() for a in np.meshgrid(*grid, indexing="ij")]
    t, s = mesh[:2]
    side = 1.0 if args.side == "left" else -1.0
    steering = np.radians(s) if pitman else s / 1e3
    total = t.size
    progress = Progress(total, sys.stderr, args.progress if args.progress is not None
                        else (total > 200_000 and _is_terminal(sys.stderr)))
    cols = [(name, c) for name, c in columns.items() if c.written(pitman, args.ball_joint)]
    failed = 0
    kinds = [column.value.kind for _, column in cols]
    f.write(format_rows([[name] for name, _ in cols], ["s"] * len(cols)))
    for start in range(0, total, CHUNK):
        _stop_if_asked()
        sl = slice(start, min(start + CHUNK, total))
        with np.errstate(all="ignore"):  # a state far out of range is a row with a reason, not a warning
            c = closure.solve(corner, t[sl] / 1e3, steering[sl], side, travel_of="ball" if args.ball_joint else "wheel",
                              rates=loads is None, jobs=args.jobs)
            ld = None if loads is None else loads.solve(corner, c, loads.spindle_loads(
                corner, c, mesh[2][sl], mesh[3][sl], rolling=args.rolling, wheel_weight=args.wheel_weight))
            inputs = dict(zip(("travel", "steering", "fz", "fy"), (m[sl] for m in mesh)))
            block = Block(corner, c, ld, inputs, steering[sl], side, args.ball_joint)
            values = [column.value.values(block) for _, column in cols]
        f.write(format_rows(values, kinds))
        failed += int(np.count_nonzero(~np.asarray((c if ld is None else ld).ok)))
        progress.update(sl.stop - sl.start)
    progress.close()
    return failed, total


class Parser(argparse.ArgumentParser):
    """argparse, with a usage error as one line (the usage is in --help)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser():
    p = Parser(prog="frontwheel", description="Irie & Ueda (1967) front-suspension kinematics.", allow_abbrev=False)
    sub = p.add_subparsers(dest="command", required=True)
    sw = sub.add_parser("sweep", help="sweep a geometry through wheel travel and steering, write a CSV",
                        description=__doc__, epilog=columns_help(), formatter_class=argparse.RawDescriptionHelpFormatter,
                        allow_abbrev=False)
    _state_options(sw)
    ld = sub.add_parser("loads", help="the force in every member over travel, steering and the tyre's forces, "
                        "write a CSV", description=__doc__,
                        epilog=columns_help(LOAD_COLUMNS),
                        formatter_class=argparse.RawDescriptionHelpFormatter, allow_abbrev=False)
    _state_options(ld)
    md = sub.add_parser("modes", help="the natural frequencies, damping ratios and modes of a wheel system at its "
                        "static corner, write a CSV", description=__doc__,
                        epilog="columns: " + ", ".join(MODE_COLUMNS) + " (the speed in m/s; the mode's number in "
                        "order of frequency; its undamped natural frequency |λ|/2π, Hz; its damping ratio -Re λ/|λ|; "
                        "what dominates it: wheel hop, steering)",
                        formatter_class=argparse.RawDescriptionHelpFormatter, allow_abbrev=False)
    _modes_options(md)
    ld.add_argument("--fz", type=lambda x: parse_range(x, "--fz"), default=None, metavar="A:B:STEP",
                    help="the tyre's vertical load, N, ≥ 0 (default 0, with a warning: the tyre then carries nothing)")
    ld.add_argument("--fy", type=lambda x: parse_range(x, "--fy"), default=np.array([0.0]), metavar="A:B:STEP",
                    help="the cornering force at the contact centre, N, + = to the vehicle's left on either wheel "
                    "(default 0)")
    ld.add_argument("--rolling", type=_option_number("--rolling"), default=0.0, metavar="N",
                    help="rolling resistance, N, against the travel (default 0)")
    ld.add_argument("--wheel-weight", type=_option_number("--wheel-weight"), default=0.0, metavar="N",
                    help="the wheel's and tyre's weight, N, at the wheel centre (default 0)")
    return p


def _modes_options(md):
    from frontwheel.motion import Parameters

    p = Parameters()
    md.add_argument("geometry", help="a .toml or Chrono .json geometry, or an example: sedan, generic, hmmwv")
    md.add_argument("--speed", type=lambda x: parse_range(x, "--speed"), default=np.array([0.0]), metavar="V",
                    help="travel speed, m/s (default 0: at rest, no slip angle, the side-force laws off; only 0 so far)")
    md.add_argument("--steering", choices=("held", "compliant"), default="held",
                    help="held: the tie rod rigid, the rack fixed; compliant: the tie rod a spring (--tie-rod-rate), "
                    "the upright's rotation about the kingpin a freedom (default held)")
    md.add_argument("--body", choices=("fixed", "model"), default="fixed", help="the body fixed (default; 'model' "
                    "is not built yet)")
    md.add_argument("--side", choices=("left", "right"), default="left",
                    help="which wheel system (default left; the right one is its mirror image, with the same modes)")
    md.add_argument("--fz", type=_option_number("--fz"), default=None, metavar="N",
                    help="the static tyre load, N (default: the weight of a quarter of Chrono's Sedan, 312.5 kg sprung "
                    "plus the wheel, times g: 3319 N with the default wheel)")
    md.add_argument("--wheel-mass", type=_option_number("--wheel-mass"), default=None, metavar="KG",
                    help=f"the wheel's mass with its tyre and spindle, kg (default {p.wheel_mass:g}: Chrono's Sedan's "
                    "spindle, wheel and tyre)")
    md.add_argument("--spring-rate", type=_option_number("--spring-rate"), default=None, metavar="N/M",
                    help="the spring's rate, N/m (default: the geometry's, its file's Spring Coefficient)")
    md.add_argument("--damping", type=_option_number("--damping"), default=None, metavar="NS/M",
                    help=f"the damper's coefficient on the spring's line, N s/m (default {p.damping:g}: the Sedan's "
                    "Shock Damping Coefficient)")
    md.add_argument("--tyre-rate", type=_option_number("--tyre-rate"), default=None, metavar="N/M",
                    help=f"the tyre's vertical rate, N/m (default {p.tyre_rate:g}: a typical passenger tyre's)")
    md.add_argument("--tie-rod-rate", type=_option_number("--tie-rod-rate"), default=None, metavar="N/M",
                    help=f"the compliant tie rod's axial rate, N/m (default {p.tie_rod_rate:g}: the steering's "
                    "compliance lumped in the tie rod, an assumption; --steering compliant only)")
    md.add_argument("--radius", type=_option_number("--radius"), metavar="R", help="tyre radius, mm (overrides the "
                    "geometry's)")
    md.add_argument("--csv", required=True, metavar="OUT",
                    help="the CSV file to write (- for standard output); written only when complete")


def _state_options(sw):
    """The options that give a geometry and its states, shared by sweep and loads."""
    sw.add_argument("geometry", help="a .toml or Chrono .json geometry, or an example: sedan, generic, hmmwv")
    sw.add_argument("--travel", type=lambda x: parse_range(x, "--travel"), metavar="A:B:STEP",
                    help="wheel travel, mm, + = bump (default 0); A to B inclusive (a last, shorter step "
                    "reaches B if STEP does not divide B - A)")
    sw.add_argument("--rack", type=lambda x: parse_range(x, "--rack"), metavar="A:B:STEP",
                    help="rack travel, mm, + = towards the vehicle's left (default 0)")
    sw.add_argument("--pitman", type=lambda x: parse_range(x, "--pitman"), metavar="A:B:STEP",
                    help="Pitman arm angle α_P, degrees (Pitman-arm geometries; default 0); beyond the steering's "
                    "own limit, if it gives one, is a warning")
    sw.add_argument("--radius", type=_option_number("--radius"), metavar="R", help="tyre radius, mm (overrides the geometry's)")
    sw.add_argument("--side", choices=("left", "right"), default="left", help="which wheel (default left)")
    sw.add_argument("--ball-joint", action="store_true",
                    help="--travel is the lower ball joint's Δz_a, as in the paper, not the wheel centre's "
                    "(the CSV then has the wheel centre's travel as solved)")
    sw.add_argument("--steering", metavar="PITMAN.json",
                    help="a Chrono PitmanArm steering JSON to steer the geometry with (replacing its own steering); "
                    "the inner tie-rod joints stay the suspension's own 'Tierod' 'Location Chassis' points, "
                    "carried by the steering link, as in Chrono")
    sw.add_argument("--steering-location", type=lambda x: parse_vector(x, "--steering-location", 3),
                    metavar="X,Y,Z", help="where the steering sits in the vehicle: its \"Location\" in the vehicle "
                    "JSON's \"Steering Subsystems\", metres (not mm), vehicle frame (default 0,0,0)")
    sw.add_argument("--steering-orientation", type=lambda x: parse_vector(x, "--steering-orientation", 4),
                    metavar="W,X,Y,Z", help="its \"Orientation\" there: a unit quaternion (w, x, y, z), Chrono's "
                    "order (default 1,0,0,0)")
    sw.add_argument("--suspension-location", type=lambda x: parse_vector(x, "--suspension-location", 3),
                    metavar="X,Y,Z", help="where the suspension sits in the vehicle: its axle's \"Suspension "
                    "Location\" in the vehicle JSON, metres (not mm) (default 0,0,0)")
    sw.add_argument("--csv", required=True, metavar="OUT",
                    help="the CSV file to write (- for standard output); written only when complete, never over "
                    "the input geometry")
    sw.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                    help="show a progress bar (default: on a terminal, for sweeps over 200000 states)")
    sw.add_argument("--jobs", type=_jobs, default=None, metavar="N",
                    help="threads to solve the linkage on (default: the machine's cores); the CSV is the same, "
                    "byte for byte, whatever N")


def _jobs(text):
    n = int(text) if re.fullmatch(r"[0-9]+", text, re.A) else 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"--jobs: a whole number of threads, at least 1, not {text!r}")
    return n


_RANGE_OPTIONS = ("--travel", "--rack", "--pitman", "--fz", "--fy", "--speed", "--rolling", "--wheel-weight", "--radius", "--steering-location", "--steering-orientation",
                  "--suspension-location")


def _join_negative_values(argv):
    """``--travel -50:50:10`` as ``--travel=-50:50:10``: argparse would read a value starting with
    '-' (other than a plain number) as an option."""
    out, it = [], iter(argv)
    for token in it:
        if token in _RANGE_OPTIONS:
            value = next(it, None)
            if value is not None and re.match(r"-\.?\d", value):
                out.append(f"{token}={value}")
                continue
            out.append(token)
            if value is not None:
                out.append(value)
        else:
            out.append(token)
    return out


# The signal that asked the command to stop, once one has.  Python drops an exception raised while a finalizer
# runs (a __del__ or a weakref callback the signal happened to land in: "Exception ignored in ..."), so the
# raise alone can be lost and the sweep would run to its end; the sweep loops look here between chunks too.
_ASKED: list[int] = []


def _terminate(signum, frame):
    _ASKED.append(signum)
    raise Interrupted(signum)


def _stop_if_asked():
    """Raise Interrupted if a signal asked the command to stop (its own raise lost in a finalizer)."""
    if _ASKED:
        raise Interrupted(_ASKED[0])


def main(argv=None) -> int:
    """The command line.  Bad input: one line on standard error, status 2; Ctrl-C, SIGTERM or SIGHUP: status 130."""
    handlers = {}
    try:
        # Ctrl-C, SIGTERM and SIGHUP (the terminal closed) stop the sweep where it is, and clean up; past the
        # file-size limit (RLIMIT_FSIZE) a write fails with EFBIG, a one-line error, instead of SIGXFSZ killing
        # the process with a core dump
        _ASKED.clear()
        for name, handler in (("SIGINT", _terminate), ("SIGTERM", _terminate), ("SIGHUP", _terminate),
                              ("SIGXFSZ", signal.SIG_IGN)):
            if hasattr(signal, name):  # (no SIGHUP, SIGXFSZ on Windows)
                sig = getattr(signal, name)
                old = signal.signal(sig, handler)
                # (the command's process, started: its signals held by frontwheel._startup until now; put back
                # what was there before that)
                handlers[sig] = _startup.ORIGINAL.get(sig, old) if old is _startup._stop else old
    except (ValueError, OSError):  # not the main thread
        pass
    try:
        args = build_parser().parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv)))
        global PROG
        PROG = f"frontwheel {args.command}"
        if args.command == "sweep":
            return sweep(args)
        if args.command == "loads":
            return loads_command(args)
        if args.command == "modes":
            return modes_command(args)
        return 2  # pragma: no cover
    except (GeometryError, UsageError) as exc:
        _say(f"{PROG}: {_one_line(exc)}")
        return 2
    except (KeyboardInterrupt, Interrupted) as exc:  # (KeyboardInterrupt: where the handlers could not be set)
        sig = exc.args[0] if isinstance(exc, Interrupted) else signal.SIGINT
        what = "interrupted (SIGINT)" if sig == signal.SIGINT else signal.Signals(sig).name
        where = getattr(exc, "incomplete", None)
        _say(f"{PROG}: {what}: stopped; " + (f"the CSV on {where} is incomplete" if where else "no output written"))
        return 130
    except MemoryError:
        _say(f"{PROG}: out of memory: make the sweep smaller")
        return 2
    finally:
        for sig, old in handlers.items():
            signal.signal(sig, old)


def _one_line(exc) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__
