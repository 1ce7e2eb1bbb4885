"""No public function takes more than 8 parameters besides `self` and the keyword conveniences that
build an options record (sqlglot's GeneratorArgs habit: one frozen record per stage, not long lists).

A convenience is a parameter named as a field of `ReaderOptions`, `EmitOptions` or `CompileOptions`
(or `reader_options`, the `load` keywords as one dict): the function builds the record from them once.
"""

from __future__ import annotations

import ast
import dataclasses

from cad2robot.api import CompileOptions, EmitOptions
from importers.limits import LIMIT_OPTIONS
from importers.options import ReaderOptions
from support import REPO

PACKAGES = ("cad2robot", "importers", "compiler", "postprocessors")
MAX_PARAMETERS = 8
CONVENIENCES = frozenset(
    {f.name for record in (ReaderOptions, EmitOptions, CompileOptions) for f in dataclasses.fields(record)}
    | set(LIMIT_OPTIONS) | {"reader_options"})


def public_functions():
    for package in PACKAGES:
        for file in sorted((REPO / package).rglob("*.py")):
            for node in ast.walk(ast.parse(file.read_text(encoding="utf-8"))):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
                    yield file.relative_to(REPO).as_posix(), node


def counted(node) -> list[str]:
    args = node.args
    names = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs]
    return [n for n in names if n not in ("self", "cls") and n not in CONVENIENCES]


def test_no_public_function_takes_more_than_eight_parameters():
    long = [f"{path}:{node.lineno} {node.name}({', '.join(counted(node))})"
            for path, node in public_functions() if len(counted(node)) > MAX_PARAMETERS]
    assert not long, "give these an options record: " + "; ".join(long)


def test_the_counter_sees_a_long_list():
    node = ast.parse("def f(self, a, b, c, d, e, f, g, h, i, *, target=None): pass").body[0]
    assert counted(node) == list("abcdefghi")  # 9: too many; `target` is EmitOptions' convenience
