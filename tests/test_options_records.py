"""Options travel as records: short parameter lists, readers of one signature, nothing guessed about a callee.

Read from the source with `ast` (every function, methods too) and plain text search.
"""

from __future__ import annotations

import ast
import dataclasses

import pytest

from cad2robot.api import CompileOptions, EmitOptions
from importers.limits import ReaderLimits
from importers.options import ReaderOptions
from support import REPO

MAX_PARAMETERS = 8
# keywords that build a record (its fields, the limits one by one, `load`'s seam keywords and the
# `reader_options` dict of them): conveniences, not parameters of their own
CONVENIENCES = {f.name for record in (ReaderOptions, ReaderLimits, EmitOptions, CompileOptions)
                for f in dataclasses.fields(record)} | {"detect_seams", "label", "reader_options"}


def _sources():
    for package in ("cad2robot", "importers"):
        for path in sorted((REPO / package).rglob("*.py")):
            yield path.relative_to(REPO).as_posix(), path.read_text(encoding="utf-8")


def _public_functions(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
            yield node


def test_no_public_function_takes_more_than_eight_parameters_besides_record_conveniences():
    too_long = {}
    for name, text in _sources():
        for node in _public_functions(ast.parse(text)):
            args = node.args
            own = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs
                   if a.arg not in ("self", "cls") and a.arg not in CONVENIENCES]
            if len(own) > MAX_PARAMETERS:
                too_long[f"{name}:{node.lineno} {node.name}"] = own
    assert too_long == {}


def test_the_compile_functions_take_the_records():
    import inspect

    from cad2robot import api, cache

    assert {"reading", "emitting", "compiling"} <= set(inspect.signature(api.compile).parameters)
    assert {"reading", "emitting"} <= set(inspect.signature(api.compile_files).parameters)
    assert list(inspect.signature(api.cache_key).parameters) == ["path", "cell", "reading", "emitting"]
    assert {"reading", "emitting"} <= set(inspect.signature(cache.compile_key).parameters)


@pytest.mark.parametrize("where", ["importers", "cad2robot/api.py"])
def test_nothing_guesses_what_a_callee_accepts(where):
    texts = {name: text for name, text in _sources() if name.startswith(where)}
    assert texts
    assert [name for name, text in texts.items() if "inspect.signature" in text or "signature(" in text] == []
    # nor tells readers apart by identity
    assert [name for name, text in texts.items() if "is mesh.read_mesh" in text or "is dxf.read_dxf" in text] == []


def test_a_record_and_its_keywords_are_not_mixed():
    import cad2robot
    from cad2robot.api import emit

    with pytest.raises(TypeError, match="either a EmitOptions or the keywords simulate"):
        emit(None, simulate=True, options=EmitOptions())
    with pytest.raises(TypeError, match="either as a ReaderOptions or as keywords"):
        cad2robot.load(REPO / "samples" / "book_linear_weld.dxf", ReaderOptions(), strict=True)


def test_records_are_frozen_and_documented_with_units():
    for record in (ReaderOptions, EmitOptions, CompileOptions):
        assert record.__dataclass_params__.frozen
        for item in dataclasses.fields(record):
            assert f"`{item.name}" in record.__doc__, (record.__name__, item.name)
    assert "mm" in ReaderOptions.__doc__
