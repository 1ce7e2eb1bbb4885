"""No check is asked for by its name: outside compiler/constraints/ no code holds a constraint's name as a string.

The table's package names its checks; the search, transits, collision scene, report, planner and settings
ask the table bound to a cell by stage and role. What counts is code: every string constant of every module
of the packages (f-string pieces included). Data is not code: report.json keys (`min_wrist_margin_deg`),
the docs and these tests may name checks. Words that are a check's name and also name something else in
the robot's own data are listed below with what they name.
"""

from __future__ import annotations

import ast

from support import REPO

PACKAGES = ("cad2robot", "compiler", "importers", "postprocessors", "benchmarks")
TABLE = REPO / "compiler" / "constraints"

# (module, word): the same word naming another thing, not a check
HOMONYMS = {
    ("compiler/robot/links.py", "wrist"): "a link solid of robots.toml",
    ("compiler/robot/links.py", "shoulder"): "a link solid of robots.toml",
    ("compiler/robot/links.py", "elbow"): "a link solid of robots.toml",
    ("compiler/robot/margins.py", "sigma_min"): "the margin's own field in margins()' table (the quantity, not the check)",
}


def names_in(source: str, names: set[str]) -> list[tuple[int, str]]:
    """(line, name) of every string constant of `source` that is one of `names`."""
    return sorted((node.lineno, node.value) for node in ast.walk(ast.parse(source))
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and node.value in names)


def test_the_finder_finds_a_check_asked_by_name():
    source = 'limit = settings.threshold("joint_speed")\ntext = f"{x} wrist"\nkey = "wrist"\n'
    assert names_in(source, {"joint_speed", "wrist"}) == [(1, "joint_speed"), (3, "wrist")]


def test_no_check_name_outside_the_constraint_table():
    from compiler.constraints import CONSTRAINTS

    names = {c.name for c in CONSTRAINTS}
    assert {"reach", "configuration", "wrist", "joint_speed", "torch_clearance"} <= names
    hits = []
    for package in PACKAGES:
        for path in sorted((REPO / package).rglob("*.py")):
            if TABLE in path.parents:
                continue
            module = path.relative_to(REPO).as_posix()
            for line, name in names_in(path.read_text(encoding="utf-8"), names):
                if (module, name) not in HOMONYMS:
                    hits.append(f"{module}:{line}: {name!r}")
    assert not hits, "checks asked for by name (ask the bound table by role instead):\n" + "\n".join(hits)


def test_the_homonyms_are_still_there():
    """A listed homonym that is gone must leave the list (so the list never hides a new lookup)."""
    from compiler.constraints import CONSTRAINTS

    names = {c.name for c in CONSTRAINTS}
    for module, word in HOMONYMS:
        found = {name for _, name in names_in((REPO / module).read_text(encoding="utf-8"), names)}
        assert word in found, (module, word)
