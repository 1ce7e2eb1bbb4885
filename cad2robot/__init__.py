"""cad2robot: CAD weld paths -> checked, timed robot programs (ABB RAPID, ARLA-like, Yaskawa INFORM).

    import cad2robot
    program = cad2robot.load("samples/book_linear_weld.dxf")
    cell = cad2robot.load_cell("irb1400")
    planned = cad2robot.plan(program, cell)
    files = cad2robot.emit(planned)              # {file name: bytes}, the robot's own language

`cad2robot.compile(path, robot=..., out_dir=...)` does all of it and writes the files atomically;
`cad2robot.compile_files(path, cell)` gives the same bytes and writes nothing. Each stage raises
its own subclass of `cad2robot.Cad2RobotError`: `InputError`, `CellError`, `PlanningError`,
`EmitError`. The names are looked up on first use, so `cad2robot.core` (the shared bottom layer
every stage imports) loads without the compiler.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

# name -> the module that defines it; each is imported on first use only
_PUBLIC = {
    "load": "cad2robot.api",
    "load_cell": "cad2robot.api",
    "plan": "cad2robot.api",
    "emit": "cad2robot.api",
    "compile": "cad2robot.api",
    "compile_files": "cad2robot.api",
    "CompileResult": "cad2robot.api",
    "CompiledFiles": "cad2robot.api",
    "EmitOptions": "cad2robot.api",
    "CompileOptions": "cad2robot.api",
    "ReaderOptions": "importers.options",
    "Cad2RobotError": "cad2robot.core.errors",
    "InputError": "importers.errors",
    "CellError": "compiler.errors",
    "PlanningError": "compiler.errors",
    "EmitError": "postprocessors.errors",
}

__all__ = [*_PUBLIC, "__version__"]


def __getattr__(name: str):
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'cad2robot' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


def __dir__():
    return sorted(__all__)
