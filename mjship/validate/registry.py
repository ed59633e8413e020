"""Registry of comparative physics checks for ``mjship validate``.

A check is a function returning a :class:`CheckResult` (or a list of them). Register it with
``@check("name", reference="...")`` in a module ``mjship/validate/checks_<topic>.py``, the
reference naming what mjship is compared with (a closed form, a paper by author and year, another
code); modules are discovered, so adding checks touches no shared file. A check may write PNG
plots into ``outdir`` and list them in ``plots``.
"""
from __future__ import annotations

import importlib
import math
import pkgutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from mjship.errors import InputError

_CHECKS: dict[str, "CheckSpec"] = {}


@dataclass
class CheckResult:
    """One compared quantity: mjship's value(s) against the reference.

    Attributes
    ----------
    name : str
        The quantity compared.
    deviation : float
        The figure compared with ``tolerance`` (relative unless the summary says otherwise).
    tolerance : float
        What the physics of the comparison allows, justified in ``summary``.
    passed : bool
        The verdict.
    summary : str
        One line: what was compared, the numbers.
    table : list of dict, optional
        Rows for the report.
    plots : list of str
        Paths of PNG plots written by the check.
    """
    name: str
    deviation: float
    tolerance: float
    passed: bool
    summary: str = ""
    table: list | None = None
    plots: list = field(default_factory=list)


@dataclass
class CheckSpec:
    """A registered check: its name, function, reference and whether it is slow."""
    name: str
    func: Callable
    reference: str
    slow: bool


def check(name, reference="", slow=False):
    """Register the decorated function as the check ``name``.

    Parameters
    ----------
    name : str
        Check name, as selected on the command line.
    reference : str
        What mjship is compared with (closed form, paper by author and year, other code).
    slow : bool
        Skipped by ``mjship validate --quick``.

    Returns
    -------
    callable
        The decorator; it returns the function unchanged.
    """
    def deco(func):
        _CHECKS[name] = CheckSpec(name, func, reference, slow)
        return func
    return deco


def discover():
    """Import every ``mjship.validate.checks_*`` module.

    Returns
    -------
    dict of str to CheckSpec
        The registered checks by name.
    """
    import mjship.validate as pkg
    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("checks_"):
            importlib.import_module(f"mjship.validate.{info.name}")
    return dict(_CHECKS)


def run_checks(outdir, names=None, include_slow=True):
    """Run the selected checks; failures inside a check become failed results, not crashes.

    Parameters
    ----------
    outdir : str or Path
        Folder for the checks' plots (created).
    names : list of str, optional
        Run only checks whose name contains one of these (slow ones included).
    include_slow : bool
        Without ``names``, run the checks marked slow too.

    Returns
    -------
    list of (CheckSpec, list of CheckResult)
        In check-name order.

    Raises
    ------
    InputError
        For a name that no check's name contains (listing the closest or all names).
    """
    checks = discover()
    check_names(names, checks)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    results = []
    for name, spec in sorted(checks.items()):
        if names and not any(n in name for n in names):
            continue
        if spec.slow and not include_slow and not names:
            continue
        try:
            out = spec.func(outdir)
            out = out if isinstance(out, list) else [out]
        except Exception as exc:  # a broken check is reported, the others still run
            out = [CheckResult(name, float("nan"), float("nan"), False, f"check raised {exc!r}")]
        results.append((spec, out))
    return results


def check_names(names, checks=None):
    """Raise :class:`InputError` for a selection name that matches no check.

    Parameters
    ----------
    names : list of str or None
        Selection, as for :func:`run_checks` (substrings of check names).
    checks : dict, optional
        The registered checks (default: :func:`discover`).
    """
    import difflib

    checks = discover() if checks is None else checks
    for n in names or ():
        if any(n in name for name in checks):
            continue
        close = difflib.get_close_matches(n, sorted(checks), n=5, cutoff=0.5)
        hint = (f"closest: {', '.join(close)}" if close
                else f"available: {', '.join(sorted(checks))}")
        raise InputError(f"no validation check name contains it ({hint}; "
                         f"`mjship validate --list` lists them all)", field="names", value=n)


def fmt_number(x, spec=".3g"):
    """``x`` formatted with ``spec``, or "-" where there is no figure (None or NaN)."""
    if x is None:
        return "-"
    try:
        if math.isnan(x):
            return "-"
    except TypeError:
        return str(x)
    return format(x, spec)


def _cell(x):
    """Text of a Markdown table cell: pipes escaped, line breaks and NaN not left in."""
    if isinstance(x, float):
        return fmt_number(x, ".4g")
    return " ".join(str(x).split()).replace("|", "\\|")


def _table_lines(table):
    keys = list(table[0])
    lines = ["", "| " + " | ".join(_cell(k) for k in keys) + " |", "|" + "---|" * len(keys)]
    for row in table:
        lines.append("| " + " | ".join(_cell(row.get(k, "")) for k in keys) + " |")
    lines.append("")
    return lines


def write_report(results, outdir):
    """Write ``report.md``: a summary table, then per check its reference, results and plots.

    Table cells have their pipes escaped; a deviation or tolerance that is not a number (NaN,
    e.g. a check that raised) shows as "-", the check's summary saying why.

    Parameters
    ----------
    results : list of (CheckSpec, list of CheckResult)
        As returned by :func:`run_checks`.
    outdir : str or Path
        Folder of the report (the plots are linked by file name).

    Returns
    -------
    Path
        The report file.
    """
    outdir = Path(outdir)
    lines = ["# mjship validation report", "",
             "| check | reference | quantity | deviation | tolerance | result |",
             "|---|---|---|---|---|---|"]
    for spec, outs in results:
        for r in outs:
            cells = (spec.name, spec.reference, r.name, fmt_number(r.deviation),
                     fmt_number(r.tolerance), "pass" if r.passed else "FAIL")
            lines.append("| " + " | ".join(_cell(c) for c in cells) + " |")
    lines.append("")
    for spec, outs in results:
        lines += [f"## {spec.name}", "", f"Reference: {spec.reference}", ""]
        for r in outs:
            lines.append(f"- **{r.name}**: {r.summary}")
            if r.table:
                lines += _table_lines(r.table)
            for p in r.plots:
                lines.append(f"![{r.name}]({Path(p).name})")
        lines.append("")
    path = outdir / "report.md"
    path.write_text("\n".join(lines))
    return path
