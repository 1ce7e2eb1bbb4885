"""The commands of the CLI, one module each (`add_arguments(parser)`, `run(args)`); what they share."""

from __future__ import annotations

import sys

SHOWN_WARNINGS = 50  # warnings printed on the terminal; report.json and `inspect --json` hold them all


def print_warnings(command: str, warnings) -> None:
    """Each warning record on its own line on stderr, place first: `cad2robot check: warning: f.dxf:12: ...`."""
    for warning in warnings[:SHOWN_WARNINGS]:
        print(f"cad2robot {command}: warning: {warning}", file=sys.stderr)
    if len(warnings) > SHOWN_WARNINGS:
        print(f"cad2robot {command}: ... and {len(warnings) - SHOWN_WARNINGS} more warning(s) (report.json and "
              "`cad2robot inspect --json` list them all)", file=sys.stderr)
    if warnings:
        sys.stderr.flush()
