"""RAPID modules read as a task reads them: which names each module declares, and which are global.

Written from the RAPID kernel's scope rules, independently of the emitter: a data object or routine
declared without LOCAL is global in the task (TASK PERS too, task-wide), a LOCAL one is seen in its
module only; module names are global. Two modules of one task may not share a global name.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

DATA = re.compile(r"^\s*(?:(LOCAL|TASK)\s+)?(CONST|VAR|PERS)\s+(\w+)\s+(\w+)\s*(?:\{[^}]*\})?\s*(?::=|;)", re.I)
ROUTINE = re.compile(r"^\s*(?:(LOCAL)\s+)?(PROC|TRAP|FUNC\s+\w+)\s+(\w+)", re.I)
MODULE = re.compile(r"^MODULE\s+(\w+)\s*(?:\(([^)]*)\))?\s*$", re.I)
ROUTINE_END = re.compile(r"^\s*(ENDPROC|ENDTRAP|ENDFUNC)\b", re.I)


@dataclass
class Declaration:
    name: str
    kind: str  # CONST / VAR / PERS, PROC / TRAP / FUNC, MODULE
    type: str  # data type, or "" for routines and modules
    scope: str  # "global", "task" or "local"
    line: int


@dataclass
class Module:
    name: str
    options: tuple[str, ...]
    declarations: list[Declaration] = field(default_factory=list)
    routines: dict[str, list[str]] = field(default_factory=dict)  # name -> statements (comments left out)

    def globals(self) -> set[str]:
        """Names the module puts into the task (its own name too), in upper case: RAPID ignores case."""
        return {self.name.upper()} | {d.name.upper() for d in self.declarations if d.scope != "local"}


def read_module(data: bytes) -> Module:
    """One module file (a `%%%` S4C+ header is skipped); AssertionError when it is no module."""
    lines = data.decode("latin-1").replace("\r\n", "\n").split("\n")
    if lines and lines[0] == "%%%":
        end = lines.index("%%%", 1)
        lines = lines[end + 1:]
    module = None
    routine = None
    for n, line in enumerate(lines, 1):
        stripped = line.strip()
        if not stripped or stripped.startswith("!"):
            continue
        if module is None:
            m = MODULE.match(stripped)
            assert m, f"line {n}: expected MODULE, found {stripped!r}"
            options = tuple(o.strip().upper() for o in (m.group(2) or "").split(",") if o.strip())
            module = Module(m.group(1), options)
            continue
        if routine is not None:
            if ROUTINE_END.match(stripped):
                routine = None
            else:
                module.routines[routine].append(stripped.split("!", 1)[0].strip())
            continue
        if m := ROUTINE.match(stripped):
            kind = m.group(2).split()[0].upper()
            module.declarations.append(Declaration(m.group(3), kind, "", "local" if m.group(1) else "global", n))
            routine = m.group(3)
            module.routines[routine] = []
        elif m := DATA.match(stripped):
            scope = {None: "global", "LOCAL": "local", "TASK": "task"}[m.group(1) and m.group(1).upper()]
            module.declarations.append(Declaration(m.group(4), m.group(2).upper(), m.group(3), scope, n))
        elif stripped.upper() == "ENDMODULE":
            return module
        else:
            raise AssertionError(f"line {n}: not a declaration at module level: {stripped!r}")
    raise AssertionError("no ENDMODULE")


def clashes(modules: list[Module]) -> dict[str, list[str]]:
    """Global name -> the modules that declare it, for every name more than one module of the task declares."""
    seen: dict[str, list[str]] = {}
    for module in modules:
        for name in module.globals():
            seen.setdefault(name, []).append(module.name)
    return {name: where for name, where in seen.items() if len(where) > 1}
