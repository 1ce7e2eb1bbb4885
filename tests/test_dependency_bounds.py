"""pyproject.toml's lower bounds and tests/oldest-versions.txt say the same versions.

The oldest-versions run (README, "Tests, golden files, benchmarks") proves the lower bounds only if
the constraints file pins each one exactly; an upper bound keeps a new major from changing results.
"""

from __future__ import annotations

import re
import tomllib

from support import REPO

PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())
REQUIREMENT = re.compile(r"^([A-Za-z0-9_.-]+)\s*>=\s*([0-9][0-9.]*)\s*,\s*<\s*([0-9][0-9.]*)$")


def release(text: str) -> tuple[int, ...]:
    parts = [int(p) for p in text.split(".")]
    while parts and parts[-1] == 0:
        parts.pop()
    return tuple(parts)


def requirements() -> list[str]:
    project = PYPROJECT["project"]
    return project["dependencies"] + [r for extra in project["optional-dependencies"].values() for r in extra]


def pinned() -> dict[str, str]:
    out = {}
    for line in (REPO / "tests" / "oldest-versions.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, version = line.split("==")
            out[name.strip().lower()] = version.strip()
    return out


def test_every_dependency_has_a_lower_and_an_upper_bound():
    for requirement in requirements():
        match = REQUIREMENT.match(requirement)
        assert match, f"{requirement!r}: give it '>=lowest,<next major' (pyproject.toml's comment says why)"
        assert release(match[2]) < release(match[3]), requirement


def test_the_oldest_constraints_pin_every_lower_bound():
    pins = pinned()
    for requirement in requirements():
        name, lowest, _ = REQUIREMENT.match(requirement).groups()
        assert name.lower() in pins, f"tests/oldest-versions.txt does not pin {name}"
        assert release(pins[name.lower()]) == release(lowest), (
            f"{name}: pyproject.toml allows >={lowest}, tests/oldest-versions.txt pins {pins[name.lower()]}")
