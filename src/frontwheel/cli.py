"""``frontwheel sweep``: a geometry swept through wheel travel and steering, one CSV row per state.

    frontwheel sweep GEOMETRY [--travel A:B:STEP] [--rack A:B:STEP | --pitman A:B:STEP]
                     [--radius R] [--side left|right] [--ball-joint] --csv OUT

GEOMETRY is a ``.toml`` file (the project's format), a Chrono ``DoubleWishbone`` ``.json`` file, or
a shipped example (sedan, generic, hmmwv).  Lengths on the command line are millimetres, the Pitman
arm's angle degrees; ``A:B:STEP`` runs from A to B inclusive, a single value is allowed, and two
ranges make a grid (travel varies slowest).
"""
from __future__ import annotations

import argparse
import csv
import math
import re
import sys

import numpy as np

from frontwheel import closure
from frontwheel.geometry import GeometryError, PitmanSteering, load

# column -> (closure output, factor, what it is)
COLUMNS = {
    "side": (None, None, "L or R"),
    "wheel_travel_mm": ("wheel_travel", 1e3, "wheel centre's vertical travel from the design pose, + = bump"),
    "dz_a_mm": ("ball_joint_dz", 1e3, "lower ball joint's vertical displacement Δz_a (the paper's stroke), + = up"),
    "rack_mm": (None, None, "inner tie-rod joint's travel along body y, + = to the vehicle's left "
                "(for a Pitman linkage: the steering link's)"),
    "pitman_deg": (None, None, "Pitman arm angle α_P (Pitman linkages only)"),
    "steer_deg": ("alpha", 180 / math.pi, "steer angle α of the paper, + = left, on both wheels"),
    "toe_in_deg": ("toe_in", 180 / math.pi, "toe-in of this wheel, + = front of the wheel inward"),
    "camber_deg": ("camber", 180 / math.pi, "camber σ of the paper, + = top outward, against the body"),
    "caster_deg": ("caster", 180 / math.pi, "caster γ, + = kingpin top rearward"),
    "kpi_deg": ("kpi", 180 / math.pi, "kingpin inclination λ, + = kingpin top inward"),
    "kingpin_rotation_deg": ("alpha_K_from_design", 180 / math.pi,
                             "kingpin rotation angle α_K of the paper (10), from its design value, + = left"),
    "scrub_mm": ("scrub_radius", 1e3, "scrub radius: contact centre outboard of the kingpin axis at the ground"),
    "trail_mm": ("trail", 1e3, "mechanical trail: kingpin axis at the ground ahead of the contact centre"),
    "kingpin_offset_mm": ("kingpin_offset", 1e3, "wheel centre outboard of the kingpin axis at its height"),
    "spring_length_mm": ("spring_length", 1e3, "spring length l_S = |PQ| (20)"),
    "motion_ratio": ("motion_ratio", 1.0, "spring compression per wheel travel, -dl_S/d(travel)"),
    "camber_gain_deg_per_m": ("camber_gain", 180 / math.pi, "dσ/d(travel)"),
    "bump_steer_deg_per_m": ("bump_steer", 180 / math.pi, "dα/d(travel)"),
    "theta_oa_deg": ("theta_oa", 180 / math.pi, "lower arm angle θ_oa (2), (16)"),
    "theta_bc_deg": ("theta_bc", 180 / math.pi, "upper arm angle θ_bc (3), (17)"),
    "ok": (None, None, "1 if the state assembled"),
    "reason": (None, None, "why not, with the offending constraint's value"),
}
CHUNK = 1 << 16


def parse_range(text: str, what: str) -> np.ndarray:
    """``A:B:STEP`` (A to B inclusive) or a single value."""
    parts = text.split(":")
    try:
        values = [float(p) for p in parts]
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
    n = math.floor((abs(b - a) + 1e-9 * step) / step)
    out = a + math.copysign(step, b - a) * np.arange(n + 1)
    if abs(out[-1] - b) > 1e-9 * step:
        out = np.append(out, b)  # B is always included
    return out


class Progress:
    def __init__(self, total, stream, enabled):
        self.total, self.stream, self.enabled, self.done = total, stream, enabled, 0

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


def sweep(args) -> int:
    try:
        g = load(args.geometry, None if args.radius is None else args.radius / 1e3)
    except GeometryError as exc:
        print(f"frontwheel sweep: {exc}", file=sys.stderr)
        return 2
    pitman = isinstance(g.steering, PitmanSteering)
    if pitman and args.rack is not None:
        print("frontwheel sweep: this geometry steers with a Pitman arm: give --pitman (degrees), not --rack",
              file=sys.stderr)
        return 2
    if not pitman and args.pitman is not None:
        print("frontwheel sweep: this geometry has rack steering: give --rack (mm), not --pitman", file=sys.stderr)
        return 2
    travel = args.travel if args.travel is not None else np.array([0.0])
    steer = (args.pitman if pitman else args.rack)
    steer = steer if steer is not None else np.array([0.0])
    t, s = (a.ravel() for a in np.meshgrid(travel, steer, indexing="ij"))
    side = 1.0 if args.side == "left" else -1.0
    steering = np.radians(s) if pitman else s / 1e3
    total = t.size
    progress = Progress(total, sys.stderr, args.progress if args.progress is not None
                        else (total > 200_000 and sys.stderr.isatty()))
    cols = [c for c in COLUMNS if c != "pitman_deg" or pitman]
    failed = 0
    with open(args.csv, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for start in range(0, total, CHUNK):
            sl = slice(start, min(start + CHUNK, total))
            c = closure.solve(g, t[sl] / 1e3, steering[sl], side, travel_of="ball" if args.ball_joint else "wheel")
            if pitman:
                rack_mm = 1e3 * g.steering.link_translation(steering[sl])[..., 1]
            else:
                rack_mm = s[sl]
            table = {}
            for col in cols:
                key, factor, _ = COLUMNS[col]
                if key is not None:
                    table[col] = np.asarray(c[key]) * factor
            # the travel input as given (the closure meets it within 1e-9 mm); the other travel as solved
            table["dz_a_mm" if args.ball_joint else "wheel_travel_mm"] = t[sl]
            table["rack_mm"] = rack_mm
            if pitman:
                table["pitman_deg"] = s[sl]
            for k in range(sl.stop - sl.start):
                row = []
                for col in cols:
                    if col == "side":
                        row.append("L" if side > 0 else "R")
                    elif col == "ok":
                        row.append(int(c.ok[k]))
                    elif col == "reason":
                        row.append(c.reason[k])
                    else:
                        v = table[col][k]
                        row.append("" if not np.isfinite(v) else f"{v:.10g}")
                w.writerow(row)
            failed += int(np.count_nonzero(~np.asarray(c.ok)))
            progress.update(sl.stop - sl.start)
    progress.close()
    print(f"frontwheel sweep: wrote {total} states of {g.name!r} to {args.csv}"
          + (f"; {failed} did not assemble (see the reason column)" if failed else ""), file=sys.stderr)
    return 0


def build_parser():
    p = argparse.ArgumentParser(prog="frontwheel", description="Irie & Ueda (1967) front-suspension kinematics.",
                                allow_abbrev=False)
    sub = p.add_subparsers(dest="command", required=True)
    sw = sub.add_parser("sweep", help="sweep a geometry through wheel travel and steering, write a CSV",
                        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter, allow_abbrev=False)
    sw.add_argument("geometry", help="a .toml or Chrono .json geometry, or an example: sedan, generic, hmmwv")
    sw.add_argument("--travel", type=lambda x: parse_range(x, "--travel"), metavar="A:B:STEP",
                    help="wheel travel, mm, + = bump (default 0); A to B inclusive (a last, shorter step "
                    "reaches B if STEP does not divide B - A)")
    sw.add_argument("--rack", type=lambda x: parse_range(x, "--rack"), metavar="A:B:STEP",
                    help="rack travel, mm, + = towards the vehicle's left (default 0)")
    sw.add_argument("--pitman", type=lambda x: parse_range(x, "--pitman"), metavar="A:B:STEP",
                    help="Pitman arm angle α_P, degrees (Pitman-arm geometries; default 0)")
    sw.add_argument("--radius", type=float, metavar="R", help="tyre radius, mm (overrides the geometry's)")
    sw.add_argument("--side", choices=("left", "right"), default="left", help="which wheel (default left)")
    sw.add_argument("--ball-joint", action="store_true",
                    help="--travel is the lower ball joint's Δz_a, as in the paper, not the wheel centre's "
                    "(the CSV then has the wheel centre's travel as solved)")
    sw.add_argument("--csv", required=True, metavar="OUT", help="the CSV file to write")
    sw.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                    help="show a progress bar (default: on a terminal, for sweeps over 200000 states)")
    return p


_RANGE_OPTIONS = ("--travel", "--rack", "--pitman", "--radius")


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


def main(argv=None) -> int:
    args = build_parser().parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv)))
    if args.command == "sweep":
        return sweep(args)
    return 2  # pragma: no cover


if __name__ == "__main__":
    sys.exit(main())
