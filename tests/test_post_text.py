"""Text safety: names from a drawing can never end a comment, a string or a statement.

Hostile layer, file and program names go through every target; the instructions must be exactly those of a tame drawing.
"""

from __future__ import annotations

import pytest

import post_fixtures as fx
from checkers import arla_check, jbi_check
from postprocessors import registry, text
from test_post_emitters import assert_matches_plan, rapid_errors

HOSTILE = [
    'WELD 0 150 21.3 10 0 "; SetDO doArcOn, 1; !',
    "WELD 1 0 0 0 100 0 \\\\ back\\slash \\U+0041 \\P",
    "WELD 0 160 22 6.5 8 0\nMoveL pEvil, v1000, fine, tool0;\r\nEND",
    "WELD 1 0 0 0 100 50 ' ARCON AC=999 ; endprogram; !! \u00e9\u00df \u03c8 \U0001F600 \u2028 \x00\x1b\x7f\x85 tail",
]
PROGRAM_NAMES = ['b"ad;\nname', "9lives", "ÄÖÜ welding ψ", "", "___", "MODULE", "program", "x" * 80]
TARGETS = [("irb1400", "rapid"), ("irb1400", "rapid-s4c"), ("irb1500", "arla"), ("hp6", "inform")]
COMMENT_START = {"rapid": "!", "rapid-s4c": "!", "arla": "!", "inform": "'"}


def hostile_program(robot: str, name: str = "book_weld"):
    layers = dict(zip(["approach", "weld", "arc", "escape"], [HOSTILE[1], HOSTILE[0], HOSTILE[2], HOSTILE[3]]))
    return fx.make_program(robot, layers=layers, name=name, source_file='C:\\cad\\evil";\n!.dxf')


def instructions(data: bytes, target: str) -> list[str]:
    """The lines that are not comments (the program's meaning)."""
    lines = data.decode("latin-1").replace("\r\n", "\n").split("\n")
    return [line for line in lines if not line.lstrip().startswith(COMMENT_START[target])
            and not line.startswith("///DATE") and not line.startswith("///COMM")]


def check(target: str, data: bytes) -> list[str]:
    if target.startswith("rapid"):
        return rapid_errors(data, s4c=target == "rapid-s4c")
    return (arla_check if target == "arla" else jbi_check).check(data)


@pytest.mark.parametrize("robot,target", TARGETS)
def test_hostile_layer_and_file_names_only_reach_comments(robot, target):
    emitter = registry.get_target(target)
    tame = emitter.emit(fx.make_program(robot))
    planned = hostile_program(robot)
    evil = emitter.emit(planned)
    assert list(evil) == list(tame)
    tame_data, evil_data = next(iter(tame.values())), next(iter(evil.values()))  # the program, first
    assert instructions(evil_data, target) == instructions(tame_data, target)
    assert check(target, evil_data) == []
    assert_matches_plan(planned, target, evil_data)
    for line in evil_data.decode("latin-1").replace("\r\n", "\n").split("\n"):
        stripped = line.lstrip()
        if stripped.startswith(COMMENT_START[target]):
            assert all(ch == " " or ch.isprintable() for ch in stripped)
            assert "\r" not in stripped and "\x85" not in stripped and "\u2028" not in stripped
    if target == "inform":
        comments = [l for l in evil_data.decode("ascii").split("\r\n") if l.startswith("'")]
        assert all(len(c) <= 33 and "'" not in c[1:] for c in comments)


@pytest.mark.parametrize("robot,target", TARGETS)
@pytest.mark.parametrize("name", PROGRAM_NAMES)
def test_any_program_name_becomes_a_valid_identifier(robot, target, name):
    files = registry.get_target(target).emit(hostile_program(robot, name=name))
    file_name, data = next(iter(files.items()))  # the program, first (RAPID: ARCSTOP.sys after it)
    if target.startswith("rapid"):
        # the name reaches only the MODULE line and the TPWrite string: check those in a small
        # module (rapidchecker takes a second per full program)
        lines = data.decode("latin-1").split("\n")
        head = lines[:lines.index(next(l for l in lines if l.startswith("MODULE"))) + 1]
        tpwrite = next(l for l in lines if l.strip().startswith("TPWrite"))
        assert tpwrite.strip() == f"TPWrite {text.rapid_string('cad2robot: ' + name)};"
        data = "\n".join(head + ["  PROC main()", tpwrite, "  ENDPROC", "ENDMODULE", ""]).encode("latin-1")
    assert check(target, data) == []
    stem = file_name.rsplit(".", 1)[0]
    limit = {"rapid": 32, "rapid-s4c": 16, "arla": 16, "inform": 8}[target]
    assert 1 <= len(stem) <= limit and stem[0].isalpha() and stem.isascii()
    assert all(ch.isalnum() or ch == "_" for ch in stem)
    keywords = {"rapid": {"MODULE"}, "rapid-s4c": {"MODULE"}, "arla": {"PROGRAM"}, "inform": set()}[target]
    assert stem.upper() not in keywords


def test_identifier_rules():
    assert text.identifier("WELD 0 150.0", 32) == "WELD_0_150_0"
    assert text.identifier("9lives", 32) == "x_9lives"
    assert text.identifier("Ärger ψ", 32) == "Arger"
    assert text.identifier("", 8, prefix="J") == "J"
    assert text.identifier("a" * 40, 32) == "a" * 32
    assert text.identifier("ab_" + "c" * 40, 3) == "ab"  # never ends on `_`
    names = text.Names(8, {"END"}, upper=True)
    assert [names.take(n) for n in ["end", "weld", "WELD", "weld"]] == ["END_2", "WELD", "WELD_2", "WELD_3"]
    long_names = text.Names(4)
    assert [long_names.take("abcdef") for _ in range(3)] == ["abcd", "ab_2", "ab_3"]


def test_rapid_string_escapes():
    assert text.rapid_string('say "hi"') == '"say ""hi"""'
    assert text.rapid_string("C:\\dir") == '"C:\\\\dir"'
    assert text.rapid_string("a\nb\x7f") == '"a\\0Ab\\7F"'
    assert text.rapid_string("é ψ") == '"é ?"'
    assert text.rapid_string("x" * 100) == '"' + "x" * 80 + '"'


def test_comment_text_is_one_printable_line():
    assert text.printable("a\nb\r\nc\x00d\u2028e") == "a b c d e"
    assert text.printable("é ψ", charset="latin-1") == "é U+03C8"
    assert text.printable("é ψ") == "U+00E9 U+03C8"
    assert text.printable("it's", forbidden="'") == "it?s"
    assert text.printable("x" * 50, max_length=10) == "xxxxxxx..."


def test_number_formatting():
    assert text.fixed(-0.0001, 3) == "0.000"
    assert text.fixed(-1.23456, 3) == "-1.235"
    assert text.trimmed(21.30, 2) == "21.3"
    assert text.trimmed(150.0, 1) == "150"
    assert text.trimmed(-0.00001, 2) == "0"
    with pytest.raises(Exception, match="non-finite"):
        text.fixed(float("nan"), 3)
