"""`cad2robot preview FILE --robot R [--cell C] [--port P] [--html OUT.html]`: see the plan in a browser.

Plans like `check`, then serves a meshcat page on 127.0.0.1 until Ctrl-C, or writes one static page. A plan
that fails a check is shown too (the seams, what was planned, the robot and a red marker at each failure),
and the command then exits 3 as `check` does: the page is for finding out why, not a program.
"""

from __future__ import annotations

import sys

from cad2robot.commands import print_warnings
from cad2robot.options import add_cell_arguments, add_drawing_arguments, cell_from_args, reader_options
from cad2robot.preview import PreviewError
from compiler.errors import PlanningError
from compiler.report import failure_lines


def add_arguments(parser) -> None:
    add_drawing_arguments(parser)
    add_cell_arguments(parser)
    parser.add_argument("--port", type=int, default=None,
                        help="web port of the live preview on 127.0.0.1 (default: the first free one from 7000)")
    parser.add_argument("--html", metavar="OUT.html", default=None,
                        help="write a standalone page (no server needed to view it) and exit")
    parser.add_argument("--no-browser", action="store_true", help="do not open a browser, only print the URL")


def run(args) -> int:
    if args.port is not None and not 0 < args.port < 65536:
        raise PreviewError(f"--port {args.port} is not a TCP port", hint="give a number from 1 to 65535")
    from cad2robot import preview
    from cad2robot.api import load, plan

    cell = cell_from_args(args)  # first: its [seams] section is read by --detect-seams
    program = load(args.file, reader_options(args, cell))
    print_warnings("preview", program.warnings)
    error = None
    try:
        planned = plan(program, cell, max_plan_s=args.max_plan_s)
    except PlanningError as failed:
        if getattr(failed, "partial", None) is None:
            raise  # nothing was planned that could be shown
        error, planned = failed, failed.partial
        for line in failure_lines(error):
            print(line)
    if args.html:
        path = preview.write_html(planned, args.html)
        print(f"wrote {path}")
    else:
        preview.serve(planned, args.port, open_browser=not args.no_browser)
    if error is None:
        return 0
    print(f"cad2robot preview: {len(error.failures)} check(s) failed; the page shows where and why; "
          "no program can be made from this plan", file=sys.stderr)
    return error.exit_code
