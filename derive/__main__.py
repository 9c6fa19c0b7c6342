"""python -m derive [--check] [--only N ... --out DIR]: derive, audit and write generated/ (or check that it is fresh)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv=None, *, records=None, files=None) -> int:
    """The command line.  ``records``: the audit's records if already at hand (the tests pass the session's
    one run), else they are derived here; ``files``: ``emit.render(records)`` if already at hand (the
    session's one rendering of those records), else rendered here."""
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    ap.add_argument("--check", action="store_true", help="regenerate in memory; exit 1 with a diff if generated/ is stale")
    ap.add_argument("--out", type=Path, default=None, help="directory to write or check (default: generated/)")
    ap.add_argument("--only", type=int, nargs="+", metavar="N",
                    help="derive and audit only equations N ... and write what they give (their records, the kernels "
                         "that implement them) to --out, which it requires: a contributor's quick look at one equation")
    ap.add_argument("--timings", action="store_true",
                    help="print each equation's audit task time in seconds ('task (n) s'; make bench reads them)")
    args = ap.parse_args(argv)
    if args.only and (args.out is None or args.check or records is not None):
        ap.error("--only writes a part of the output: give it --out DIR (not generated/), and not --check")

    from derive import emit
    from derive.audit import run_audit

    if records is None:
        timings = {} if args.timings else None
        records = run_audit(timings=timings, only=args.only)
        for number, seconds in sorted((timings or {}).items()):
            print(f"task ({number}) {seconds:.3f} s")
    if files is None:
        files = emit.render(records, only=args.only)
    root = args.out or emit.GENERATED
    if args.check:
        diffs = emit.stale(files, root)
        if diffs:
            sys.stdout.write("".join(diffs))
            print(f"{root} is stale: {len(diffs)} file(s) differ; run `make derive`", file=sys.stderr)
            return 1
        print(f"{root} is fresh ({len(files)} files)")
        return 0
    written = emit.write(files, root)
    bad = [r for r in records if r["verdict"] == "undetermined"]
    for r in records:
        print(f"({r['number']}) {r['verdict']}")
    print(f"wrote {len(written)} of {len(files)} files to {root} (the others were unchanged)")
    if bad:
        print(f"undetermined: {[r['number'] for r in bad]}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
