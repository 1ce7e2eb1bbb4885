"""`cad2robot check FILE --robot R [--cell C] [--report report.json] [--trajectory traj.csv]`.

Plans the drawing and checks every sample; exit 0 when every check holds, 3 when one fails, 2 on bad input.
"""

from __future__ import annotations

import sys

from cad2robot.commands import print_warnings
from cad2robot.options import add_cell_arguments, add_drawing_arguments, cell_from_args, reader_options
from compiler.errors import PlanningError
from cad2robot.progress import Progress
from compiler.report import failure_lines, segment_table, write_report, write_trajectory


def add_arguments(parser) -> None:
    add_drawing_arguments(parser)
    add_cell_arguments(parser)
    parser.add_argument("--report", metavar="JSON", help="write the plan report (report.json) here")
    parser.add_argument("--trajectory", metavar="CSV", help="write the sampled joint trajectory (traj.csv) here")


def run(args) -> int:
    from cad2robot.api import load, plan

    program = load(args.file, **reader_options(args))
    print_warnings("check", program.warnings)
    cell = cell_from_args(args)
    progress = Progress()
    try:
        planned = plan(program, cell, progress=progress)
    except PlanningError as error:
        progress.close()
        for line in failure_lines(error):
            print(line)
        if args.report and getattr(error, "report", None) is not None:
            write_report(args.report, error.report, program.warnings)
        print(f"cad2robot check: {len(error.failures)} check(s) failed; no program can be made from this plan",
              file=sys.stderr)
        return error.exit_code
    progress.close()
    print(segment_table(planned.report))
    if args.report:
        write_report(args.report, planned.report, program.warnings)
    if args.trajectory:
        write_trajectory(args.trajectory, planned)
    return 0
