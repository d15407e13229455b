"""The ``afnav`` command: run, experiment, scenario, export, replay, plot, bench.

``plot`` and ``bench`` find their kinds as modules of ``afnav.plots`` and ``afnav.bench``: each
module has a docstring (its help), ``add_arguments(parser)`` and ``main(args) -> int``.
``run``, ``experiment``, ``scenario``, ``export`` and ``replay`` live in ``afnav.commands``, with the same two functions.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys


def _add_kinds(sub, package: str, dest: str) -> None:
    pkg = importlib.import_module(package)
    kinds = sub.add_subparsers(dest=dest, required=True, metavar="KIND")
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"{package}.{info.name}")
        doc = (mod.__doc__ or "").strip().splitlines()
        p = kinds.add_parser(info.name, help=doc[0] if doc else None, description=mod.__doc__)
        mod.add_arguments(p)
        p.set_defaults(_main=mod.main)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="afnav", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in ("run", "experiment", "scenario", "export", "replay"):
        try:
            mod = importlib.import_module(f"afnav.commands.{name}")
        except ModuleNotFoundError:
            continue
        p = sub.add_parser(name, help=(mod.__doc__ or "").strip().splitlines()[0], description=mod.__doc__)
        mod.add_arguments(p)
        p.set_defaults(_main=mod.main)
    _add_kinds(sub.add_parser("plot", help="draw figures (flow lines, masks, energyscapes, ...)"),
               "afnav.plots", "kind")
    _add_kinds(sub.add_parser("bench", help="measure speed and memory"), "afnav.bench", "target")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args._main(args) or 0)
    except (ValueError, FileNotFoundError) as e:
        print(f"afnav {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
