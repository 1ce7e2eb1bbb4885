"""WELD label grammar: the forms docs/sources.md section 1 allows and every error it must give."""

from __future__ import annotations

import pytest

from importers.errors import InputError
from importers.labels import is_weld_layer, label_or_none, parse_label


def test_book_labels_read_in_si_units():
    approach = parse_label("WELD 1 0 0 0 100 0")
    assert (approach.type, approach.current_a, approach.voltage_v) == (1, 0.0, 0.0)
    assert approach.wire_feed_m_min is None  # 0 = unset
    assert approach.speed_m_s == pytest.approx(0.1)
    assert approach.zone_m == 0.0
    assert not approach.is_weld

    weld = parse_label("WELD 0 150.0 21.3 10 0")
    assert weld.is_weld and weld.type == 0
    assert (weld.current_a, weld.voltage_v) == (150.0, 21.3)
    assert weld.wire_feed_m_min is None  # 5-number form
    assert weld.speed_m_s == pytest.approx(0.010)
    assert weld.text == "WELD 0 150.0 21.3 10 0"

    escape = parse_label("WELD 1 0 0 0 100 50")
    assert escape.zone_m == pytest.approx(0.050)


def test_six_number_form_keeps_wire_feed_in_m_per_min():
    label = parse_label("WELD 0 180 22.5 9.5 8 2")
    assert label.wire_feed_m_min == 9.5
    assert label.speed_m_s == pytest.approx(0.008)
    assert label.zone_m == pytest.approx(0.002)


@pytest.mark.parametrize(
    "name",
    ["weld 0 150 21.3 10 0", "Weld   0  150   21.3 10    0", "  WELD 0 150 21.3 10 0  ", "WELD 0 1.5e2 21.3 +10 .0"],
)
def test_case_and_runs_of_spaces(name):
    label = parse_label(name)
    assert (label.current_a, label.voltage_v, label.speed_m_s) == (150.0, 21.3, pytest.approx(0.01))
    assert label.text == name  # kept exactly


def test_underscore_form_accepted_only_with_five_or_six_numbers():
    label = parse_label("WELD_1_0_0_100_0")
    assert label.type == 1 and label.speed_m_s == pytest.approx(0.1)
    six = parse_label("WELD_0_150_21_8_10_0")
    assert six.wire_feed_m_min == 8.0


def test_r12_mangled_label_is_refused_with_the_reason():
    with pytest.raises(InputError) as caught:
        parse_label("WELD_0_150_0_21_3_10_0", file="part.dxf", line=42)
    text = str(caught.value)
    assert "R12" in text and "R2000" in text
    assert "part.dxf:42" in text and "'WELD_0_150_0_21_3_10_0'" in text
    assert caught.value.layer == "WELD_0_150_0_21_3_10_0"


@pytest.mark.parametrize(
    "name, words",
    [
        ("WELD 0 150 21.3 0 0", ["speed", "not positive"]),
        ("WELD 0 150 21.3 -10 0", ["speed"]),
        ("WELD 0 150 21.3 10 -1", ["zone", "negative"]),
        ("WELD 0 -150 21.3 10 0", ["current", "negative"]),
        ("WELD 0 150 -21.3 10 0", ["voltage", "negative"]),
        ("WELD 0 150 21.3 -4 10 0", ["wire feed", "negative"]),
        ("WELD 0 150 nan 10 0", ["finite"]),
        ("WELD 0 150 21.3 inf 0", ["finite"]),
        ("WELD 0 150 21.3 1e999 0", ["finite"]),
        ("WELD 2 150 21.3 10 0", ["type"]),
        ("WELD 0.5 150 21.3 10 0", ["type"]),
        ("WELD 0 150 21.3 10", ["4 numbers", "5 or 6"]),
        ("WELD 0 150 21.3 1 2 10 0", ["7 numbers"]),
        ("WELD", ["0 numbers"]),
        ("WELD 0 150 21,3 10 0", ["'21,3'", "comma"]),
        ("WELD 0 150 volts 10 0", ["'volts'", "not a number"]),
        ("WELD_TABLE", ["'_'"]),
    ],
)
def test_bad_labels_name_the_layer(name, words):
    with pytest.raises(InputError) as caught:
        parse_label(name, file="f.dxf", line=7)
    text = str(caught.value)
    assert f"layer {name!r}" in text and "f.dxf:7" in text
    for word in words:
        assert word in text
    assert "\n" not in text


def test_workpiece_layers_are_not_labels():
    for name in ["WELDING_TABLE", "Welder", "0", "PLATE", "TABLE WELD 0 1 2 3 4", "WELDS 0 150 21 10 0"]:
        assert not is_weld_layer(name)
        assert label_or_none(name) is None
    assert is_weld_layer("weld_1_0_0_100_0") and is_weld_layer("WELD 0 1 1 1 1")


@pytest.mark.parametrize("name", ["WELD0 150 21 10 0", "WELD-1 0 0 100 0", "weld.0 150 21 10 0", "WELD#1"])
def test_near_miss_layer_names_are_errors_naming_the_layer_not_workpiece(name):
    # a layer that starts with WELD and no letter after it is meant as a label: refusing it
    # beats dropping the seam into the workpiece without a word
    assert is_weld_layer(name)
    with pytest.raises(InputError) as caught:
        label_or_none(name, file="f.dxf", line=3)
    text = str(caught.value)
    assert f"f.dxf:3, layer {name!r}" in text and f"has {name[4]!r} where a space must follow WELD" in text
    assert "rename the layer" in text


@pytest.mark.parametrize("space", ["\t", "\u00a0", "\u2007", "\u202f", "\u3000", "\u2003", " \t ", "\x0b"])
def test_any_unicode_whitespace_separates_the_fields(space):
    name = space.join(["WELD", "0", "150.5", "21.3", "10", "2"])
    label = label_or_none(name)
    assert label is not None and label.text == name
    assert (label.type, label.current_a, label.voltage_v, label.wire_feed_m_min) == (0, 150.5, 21.3, None)
    assert (label.speed_m_s, label.zone_m) == pytest.approx((0.010, 0.002))
    assert label_or_none(space + name + space) is not None  # around the label too
