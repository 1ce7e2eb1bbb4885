"""Text of controller programs: number formatting, identifiers, strings and comments.

Everything that reaches program text from outside (layer names, file names, labels) goes through here.
"""

from __future__ import annotations

import hashlib
import math
import re
import unicodedata
from dataclasses import dataclass

from .errors import EmitError


# ---------------------------------------------------------------- numbers

def fixed(value: float, decimals: int) -> str:
    """`value` with exactly `decimals` decimals; never `-0.000`, never `nan`/`inf`."""
    value = float(value)
    if not math.isfinite(value):
        raise EmitError(f"cannot write the non-finite number {value!r} into a program",
                        hint="this is a bug in the planner: report it with the input file")
    text = f"{value:.{decimals}f}"
    if text.lstrip("-").strip("0.") == "":  # every printed digit is zero
        text = text.lstrip("-")
    return text


def trimmed(value: float, decimals: int) -> str:
    """Like `fixed`, without trailing zeros (`100`, `21.3`): for speeds, zones and weld values."""
    text = fixed(value, decimals)
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


# ---------------------------------------------------------------- identifiers

_NOT_IDENT = re.compile(r"[^A-Za-z0-9_]+")


def identifier(text: str, max_length: int, *, prefix: str = "x", upper: bool = False) -> str:
    """A controller identifier from free text: ASCII letters, digits and `_`, a letter first.

    Accents are dropped (`é` -> `e`), any other character run becomes one `_`.
    """
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode("ascii")
    name = _NOT_IDENT.sub("_", ascii_text).strip("_")
    name = re.sub("_+", "_", name)
    if not name or not name[0].isalpha():
        name = prefix + ("_" if name and prefix[-1:] != "_" else "") + name
    name = name[:max_length].rstrip("_") or prefix[:max_length]
    return name.upper() if upper else name


class Names:
    """Unique identifiers under one length limit; case-insensitive like RAPID, ARLA and INFORM."""

    def __init__(self, max_length: int, reserved: set[str] | frozenset[str] = frozenset(), *, upper: bool = False):
        self.max_length = max_length
        self.upper = upper
        self._taken = {word.upper() for word in reserved}

    def take(self, wanted: str, *, prefix: str = "x") -> str:
        base = identifier(wanted, self.max_length, prefix=prefix, upper=self.upper)
        name = base
        counter = 2
        while name.upper() in self._taken:
            suffix = f"_{counter}"
            name = base[: self.max_length - len(suffix)] + suffix
            counter += 1
        self._taken.add(name.upper())
        return name

    def reserve(self, name: str) -> None:
        self._taken.add(name.upper())


_BASE36 = "0123456789abcdefghijklmnopqrstuvwxyz"


def short_tag(text: str, length: int = 3) -> str:
    """`length` base-36 characters of the SHA-1 of `text`: what tells two cut-down names apart."""
    number = int.from_bytes(hashlib.sha1(text.encode("utf-8")).digest()[:8], "big")
    out = []
    for _ in range(length):
        number, digit = divmod(number, 36)
        out.append(_BASE36[digit])
    return "".join(out)


@dataclass(frozen=True)
class NameRules:
    """What a program name may be on a target, declared by its emitter (`Emitter.name_rules`).

    A letter, then letters, digits and `_`; at most `max_length` characters; all capitals when
    `upper`; none of `reserved` (compared without case). `simulate_suffix` ends the name of the
    program written with `--simulate`, so it never takes the real program's name and file.
    """

    max_length: int
    upper: bool = False
    reserved: frozenset[str] = frozenset()
    simulate_suffix: str = "_SIM"
    what: str = "program name"

    def describe(self) -> str:
        letters = "A-Z" if self.upper else "A-Z, a-z"
        return f"1-{self.max_length} characters {letters}, 0-9, _, a letter first"

    def problem(self, name: str) -> str | None:
        """Why `name` cannot be a program name here, or None."""
        pattern = r"[A-Z][A-Z0-9_]*" if self.upper else r"[A-Za-z][A-Za-z0-9_]*"
        if not re.fullmatch(pattern, name) or len(name) > self.max_length:
            return f"{name!r} is not a {self.what}: {self.describe()}"
        if name.upper() in {word.upper() for word in self.reserved}:
            return f"{name!r} is a reserved word here"
        return None

    def derived(self, wanted: str, *, simulate: bool = False, prefix: str = "P") -> str:
        """A name from free text (a drawing's name): sanitised, cut to the length, and when it had
        to be cut, ended with a 3-character tag of the whole text, so that two names that only
        differ after the cut (`frame_rev1`, `frame_rev2` on an 8-character target) stay apart."""
        suffix = self.simulate_suffix if simulate else ""
        suffix = suffix.upper() if self.upper else suffix
        base = identifier(wanted or "weld", 10 ** 6, prefix=prefix, upper=self.upper)
        if base.upper() in {word.upper() for word in self.reserved}:
            base = prefix + "_" + base
        if len(base) + len(suffix) <= self.max_length:
            return base + suffix
        tag = short_tag(wanted)
        tag = tag.upper() if self.upper else tag
        return base[: self.max_length - len(suffix) - len(tag)] + tag + suffix


# ---------------------------------------------------------------- comments and strings

def printable(text: str, *, charset: str = "ascii", forbidden: str = "", max_length: int | None = None) -> str:
    """`text` made safe for a one-line comment.

    Control characters (newlines included) become a space, characters the file's `charset`
    cannot hold become `U+XXXX`, and every character of `forbidden` becomes `?`; so nothing
    that came from a drawing can end the comment or the line.
    """
    if text.isascii() and text.isprintable() and not any(char in text for char in forbidden):
        # printable ASCII (no control character, every charset holds it): each character stays itself
        out = [text]
    else:
        out = _printable_chars(text, charset, forbidden)
    result = " ".join("".join(out).split())
    if max_length is not None and len(result) > max_length:
        result = result[: max(0, max_length - 3)] + "..." if max_length > 3 else result[:max_length]
    return result


def _printable_chars(text: str, charset: str, forbidden: str) -> list:
    out = []
    for char in text:
        if unicodedata.category(char)[0] == "C" or char in "\u2028\u2029":
            out.append(" ")
            continue
        if char in forbidden:
            out.append("?")
            continue
        try:
            char.encode(charset)
        except UnicodeEncodeError:
            out.append(f"U+{ord(char):04X}")
            continue
        out.append(char)
    return out


def rapid_string(text: str, *, max_length: int = 80) -> str:
    """A RAPID string literal (quotes included): ISO-8859-1, `"` and `\\` doubled, controls as `\\hh`.

    ABB "Technical reference manual - RAPID kernel", section on string literals: strings
    hold at most 80 characters; a character outside ISO-8859-1 becomes `?`.
    """
    out = []
    length = 0
    for char in text:
        if ord(char) > 0xFF:
            char = "?"
        if char == '"':
            piece = '""'
        elif char == "\\":
            piece = "\\\\"
        elif ord(char) < 0x20 or 0x7F <= ord(char) < 0xA0:
            piece = f"\\{ord(char):02X}"
        else:
            piece = char
        if length + 1 > max_length:
            break
        out.append(piece)
        length += 1  # the controller counts characters, not escapes
    return '"' + "".join(out) + '"'
