"""The command line of reentry_plot, run by `reentry plot|compare|report` (and usable alone)."""

import argparse
import json
import sys

from . import PlotError, compare, corridor_report, montecarlo_report, plot, report, sweep_report


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m reentry_plot")
    sub = p.add_subparsers(dest="command", required=True)
    a = sub.add_parser("plot", help="the standard figures of a trajectory CSV, a LOAD.DAT or a "
                                    "Monte Carlo CSV")
    a.add_argument("table")
    a.add_argument("-o", "--out", required=True)
    a.add_argument("--title")
    a.add_argument("--format", choices=("png", "svg"))
    c = sub.add_parser("compare", help="a run against reference data: overlay, RMS and max")
    c.add_argument("run")
    c.add_argument("flight")
    c.add_argument("--x", default="altitude")
    c.add_argument("--y", default="velocity")
    c.add_argument("-o", "--out")
    c.add_argument("--json", action="store_true")
    c.add_argument("--format", choices=("png", "svg"))
    r = sub.add_parser("report", help="one self-contained HTML page")
    r.add_argument("--csv", required=True)
    r.add_argument("--summary", required=True)
    r.add_argument("-o", "--out", required=True)
    r.add_argument("--meta", help="what made the report and the inputs (reentry's JSON)")
    r.add_argument("--title")
    m = sub.add_parser("montecarlo-report", help="a Monte Carlo's self-contained HTML page")
    m.add_argument("--csv", required=True)
    m.add_argument("--summary", required=True)
    m.add_argument("--meta")
    m.add_argument("-o", "--out", required=True)
    m.add_argument("--title")
    w = sub.add_parser("sweep-report", help="a sweep's self-contained HTML page")
    w.add_argument("--summary", required=True)
    w.add_argument("--meta")
    w.add_argument("-o", "--out", required=True)
    w.add_argument("--title")
    k = sub.add_parser("corridor-report", help="a corridor's self-contained HTML page")
    k.add_argument("--summary", required=True)
    k.add_argument("--meta")
    k.add_argument("-o", "--out", required=True)
    k.add_argument("--title")
    args = p.parse_args(argv)
    try:
        if args.command == "plot":
            plot(args.table, args.out, args.title, args.format)
        elif args.command == "compare":
            if args.json and args.out == "-":
                raise PlotError("--json and -o - both write to standard output; give the figure "
                                "a file name, or leave out --json (the text then goes to "
                                "standard error)")
            res = compare(args.run, args.flight, args.x, args.y, args.out, args.format)
            # With the figure on standard output, the text goes to standard error.
            text = sys.stderr if args.out == "-" else sys.stdout
            if args.json:
                print(json.dumps(res, indent=2))
            else:
                yu = res["y_unit"].replace("_", "/")
                print(f"{res['y']} vs {res['x']}: {res['points']} points of {res['run']} within "
                      f"{res['flight']}'s range", file=text)
                for note in res["notes"]:
                    print(f"  {note}", file=text)
                print(f"  RMS difference  {res['rms_difference']:.6g} {yu}", file=text)
                print(f"  max difference  {res['max_difference']:.6g} {yu} at {res['x']} = "
                      f"{res['max_difference_at']:.6g} {res['x_unit'].replace('_', '/')}",
                      file=text)
                if args.out and args.out != "-":
                    print(f"  figure: {args.out}", file=text)
        elif args.command == "corridor-report":
            corridor_report(args.summary, args.out, args.meta, args.title)
        elif args.command == "sweep-report":
            sweep_report(args.summary, args.out, args.meta, args.title)
        elif args.command == "montecarlo-report":
            montecarlo_report(args.csv, args.summary, args.out, args.meta, args.title)
        else:
            report(args.csv, args.summary, args.out, args.title, args.meta)
    except PlotError as e:
        print(f"reentry: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
