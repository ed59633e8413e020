"""``mjship plugins [NAME ...] [--markdown]``: the force plugins that scenario files can name,
with what each adds and its parameters (units, defaults), generated from the plugin classes."""
from __future__ import annotations


def add_parser(sub):
    """Register the ``plugins`` subcommand."""
    p = sub.add_parser("plugins", help="list the force plugins and their parameters")
    p.add_argument("names", nargs="*", help="show only these plugins (default: all)")
    p.add_argument("--markdown", action="store_true",
                   help="print the Markdown catalogue (the one in docs/plugins.md)")
    p.set_defaults(func=run)


def run(args):
    """Print the catalogue; returns the exit code."""
    from mjship.sim import catalogue, registry

    if args.names:
        for i, name in enumerate(args.names):
            cls = registry.find(name, field=f"names[{i}]")
            print(catalogue.entry_markdown(name, cls))
        return 0
    print(catalogue.catalogue_markdown() if args.markdown else catalogue.catalogue_text())
    return 0
