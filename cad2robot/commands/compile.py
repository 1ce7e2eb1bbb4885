"""`cad2robot compile FILE --robot R [--target T] [-o DIR] [--simulate] ...`: plan, then write the robot program.

Fail closed and atomic: nothing is written unless planning and emitting both succeed; files appear by rename at the end.
"""

from __future__ import annotations

from cad2robot.commands import print_warnings
from cad2robot.options import add_cell_arguments, add_drawing_arguments, cell_from_args, reader_options
from cad2robot.progress import Progress


def add_arguments(parser) -> None:
    add_drawing_arguments(parser)
    add_cell_arguments(parser)
    parser.add_argument("--target", help="program language (`cad2robot targets`); default: the robot's own")
    parser.add_argument("--force-target", action="store_true",
                        help="write the target even when it is not the robot controller's language")
    parser.add_argument("-o", "--output-dir", metavar="DIR", default=".", help="directory for the programs (default .)")
    parser.add_argument("--simulate", action="store_true",
                        help="the same motion with the arc never lit (no arc instructions)")
    parser.add_argument("--name", metavar="NAME",
                        help="program name: module, routine and file (default: from the drawing, cut to the "
                             "target's rules and kept apart by a short tag)")
    parser.add_argument("--main", action="store_const", const=True, default=None,
                        help="RAPID: also write a PROC main that calls the program (for a task without one; "
                             "the default of rapid-s4c, whose .prg replaces the whole program when opened)")
    parser.add_argument("--no-main", dest="main", action="store_const", const=False,
                        help="RAPID: write no PROC main, not even for rapid-s4c")
    parser.add_argument("--report", metavar="R.json", help="also write the plan report (as `check --report`)")
    parser.add_argument("--trajectory", metavar="T.csv", help="also write the sampled joint trajectory")
    parser.add_argument("--preview", metavar="OUT.html", help="also write the browser preview page")
    parser.add_argument("--cache", metavar="DIR", help="content-addressed cache: an unchanged drawing, cell, robot and "
                        "target give the stored program without planning (--trajectory and --preview always plan)")


def run(args) -> int:
    from cad2robot.api import CompileOptions, EmitOptions, compile

    cell = cell_from_args(args)  # first: its [seams] section is read by --detect-seams
    reading = reader_options(args, cell)
    emitting = EmitOptions(target=args.target, simulate=args.simulate, force_target=args.force_target,
                           name=args.name, main=args.main)
    progress = Progress()
    compiling = CompileOptions(out_dir=args.output_dir, report=args.report, trajectory=args.trajectory,
                               preview=args.preview, cache=args.cache, progress=progress,
                               warn=lambda found: print_warnings("compile", found), max_plan_s=args.max_plan_s)
    try:
        result = compile(args.file, cell=cell, reading=reading, emitting=emitting,
                         compiling=compiling)
    finally:
        progress.close()
    report = result.report
    if report.get("cycle_time_s") is not None:
        print(f"cycle {report['cycle_time_s']:.2f} s, weld {report['weld_time_s']:.2f} s, air {report['air_time_s']:.2f} s"
              + (" (from the cache)" if result.cached else ""))
    for path in result.written:
        print(f"wrote {path}")
    if args.simulate:
        print("simulation: the arc is never lit in these programs")
    return 0
