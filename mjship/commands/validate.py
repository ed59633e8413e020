"""``mjship validate``: run the comparative physics checks and write a report."""
from mjship.validate.registry import fmt_number, run_checks, write_report


def add_parser(sub):
    """Register the ``validate`` subcommand on the argparse subparsers ``sub``."""
    p = sub.add_parser("validate", help="run comparative physics checks against references")
    p.add_argument("names", nargs="*", help="run only checks whose name contains one of these")
    p.add_argument("--out", default="validate_report", help="report folder (report.md + PNGs)")
    p.add_argument("--quick", action="store_true", help="skip checks marked slow")
    p.add_argument("--list", action="store_true", help="list the checks and exit")
    p.set_defaults(func=run)


def run(args):
    """Run ``mjship validate`` with the parsed ``args`` (writes the report); returns 1 when a
    check fails, else 0."""
    if args.list:
        from mjship.validate.registry import discover
        for name, spec in sorted(discover().items()):
            print(f"{name:40s} {spec.reference}")
        return 0
    results = run_checks(args.out, args.names, include_slow=not args.quick)
    path = write_report(results, args.out)
    n_fail = 0
    for spec, outs in results:
        for r in outs:
            n_fail += not r.passed
            line = f"{'pass' if r.passed else 'FAIL'}  {spec.name}: {r.name}: "
            if fmt_number(r.deviation) == fmt_number(r.tolerance) == "-":   # e.g. it raised
                line += r.summary
            else:
                line += (f"deviation {fmt_number(r.deviation)} "
                         f"(tolerance {fmt_number(r.tolerance)})")
            print(line)
    print(f"report: {path}")
    return 1 if n_fail else 0
