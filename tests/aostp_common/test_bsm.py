"""The strict IATA BSM parser and encoder (aostp_common.bsm)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import aostp_common
from aostp_common.bsm import (
    LB_TO_KG,
    BsmError,
    encode_bsm,
    parse_bsm,
    parse_bsm_stream,
)

MALFORMED = Path(__file__).parents[1] / "data" / "malformed_bsm"
SAMPLE = Path(aostp_common.__file__).parent / "data" / "sample_flight.bsm"

NOTES_EXAMPLE = (
    "BSM\r\n.V/1LFRA\r\n.F/LH400/15MAR/JFK/Y\r\n.N/0220123456001\r\n.S/Y/23C/C/045\r\n"
    ".W/K/1/23\r\n.P/1MUELLER/ANNAMRS\r\n.L/X7K2QP\r\nENDBSM\r\n"
)


def _read(path: Path) -> str:
    data = path.read_bytes()
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _bsm(*elements: str, header: str = "BSM") -> str:
    return "\r\n".join([header, *elements, "ENDBSM"]) + "\r\n"


BASE = (".V/1LFRA", ".F/LH400/15MAR/JFK/Y", ".N/0220123456001", ".W/K/1/23")


# --------------------------------------------------------------------------------------------
# valid messages


def test_notes_example_parses_every_field() -> None:
    msg = parse_bsm(NOTES_EXAMPLE)
    assert msg.raw_text == NOTES_EXAMPLE
    assert (msg.message_type, msg.status) == ("BSM", None)
    assert (msg.version, msg.source_indicator, msg.airport, msg.part) == (1, "L", "FRA", None)
    assert (msg.flight, msg.airline, msg.flight_date, msg.destination, msg.travel_class) == (
        "LH400", "LH", "15MAR", "JFK", "Y")
    assert msg.tag_numbers == ("0220123456",) and msg.tag_number == "0220123456"
    assert msg.tag_count == 1
    assert (msg.weight_unit, msg.pieces, msg.total_weight) == ("K", 1, 23.0)
    assert msg.total_weight_kg == 23.0 and msg.weight_kg == 23.0 and msg.weight_known
    assert (msg.passenger_count, msg.passenger_name) == (1, "MUELLER/ANNAMRS")
    assert msg.category == 3
    assert msg.elements == (("V", "1LFRA"), ("F", "LH400/15MAR/JFK/Y"), ("N", "0220123456001"),
                            ("S", "Y/23C/C/045"), ("W", "K/1/23"), ("P", "1MUELLER/ANNAMRS"),
                            ("L", "X7K2QP"))


def test_public_examples_from_the_notes_parse() -> None:
    avinor = parse_bsm(_bsm(".V/1LOSL", ".F/SK4416/05FEB/TOS/C", ".N/0117814872001",
                            ".S/N/05A/C/051/051//N/I", ".W/P/1", ".P/XXXXXXXX/XXXXXXX",
                            ".E/PRIO"))
    assert (avinor.airport, avinor.flight, avinor.tag_number) == ("OSL", "SK4416", "0117814872")
    assert avinor.weight_unit == "P" and avinor.pieces == 1 and avinor.weight_kg is None
    perf = parse_bsm(_bsm(".V/1LMSQ", ".J/S///01OCT/124657Z/TX000239/TXS13",
                          ".F/B2925/01OCT/AER", ".N/0628143615001", ".S/Y/7F/C/037",
                          ".P/PRAKOFYEVA/VOLHA", ".R/EAT1251", ".W/K/1/17"))
    assert (perf.airline, perf.travel_class, perf.weight_kg) == ("B2", None, 17.0)


def test_fixture_with_14_digit_tag_is_rejected_and_13_digits_gives_three_tags() -> None:
    lines = (".V/1TADD/PART1", ".I/ET2619/13JAN/BKK", ".F/LH599/13JAN/FRA/X",
             ".N/02207501805003", ".W/K/3/59", ".P/KANTOR/INGELINTMRS", ".L/BBVBEU")
    with pytest.raises(BsmError, match=r"^element \.N/: .*14 digits"):
        parse_bsm(_bsm(*lines))
    fixed = parse_bsm(_bsm(*(ln.replace("02207501805003", "0220750180003") for ln in lines)))
    assert fixed.tag_numbers == ("0220750180", "0220750181", "0220750182")
    assert fixed.part == 1 and fixed.source_indicator == "T"
    assert fixed.total_weight_kg == 59.0 and fixed.weight_kg is None  # 3 pieces: no per-bag


def test_sample_flight_parses() -> None:
    results = parse_bsm_stream(_read(SAMPLE))
    assert [r.reason for r in results] == [""] * 5
    msgs = [r.message for r in results]
    assert [m.tag_number for m in msgs] == [f"022012345{i}" for i in range(6, 10)] + [
        "0220123460"]
    assert [m.weight_kg for m in msgs] == [23.0, 6.8, 11.4, 20 * LB_TO_KG, None]
    assert {m.flight for m in msgs} == {"LH400"}
    assert [r.line for r in results] == [1, 10, 19, 29, 38]


def test_pounds_are_converted_to_kg() -> None:
    msg = parse_bsm(_read(MALFORMED / "pounds_unit.bsm"))
    assert (msg.weight_unit, msg.total_weight) == ("L", 33.0)
    assert msg.weight_kg == pytest.approx(14.96854821, abs=1e-8)
    assert not msg.exceeds(15.0)


def test_absent_weight_gives_none() -> None:
    msg = parse_bsm(_read(MALFORMED / "absent_weight.bsm"))
    assert msg.weight_kg is None and msg.total_weight_kg is None
    assert msg.weight_unit is None and msg.pieces is None and not msg.weight_known
    assert not msg.exceeds(0.0)
    piece_only = parse_bsm(_bsm(*BASE[:3], ".W/K/1"))
    assert piece_only.weight_kg is None and piece_only.pieces == 1


def test_heavy_bag_is_not_a_parse_error_but_exceeds_the_limit() -> None:
    msg = parse_bsm(_read(MALFORMED / "above_cell_limit.bsm"))
    assert msg.weight_kg == 32.0
    assert msg.exceeds(15.0) and not msg.exceeds(32.0)


def test_several_pieces_have_no_per_bag_weight() -> None:
    msg = parse_bsm(_bsm(".V/1LFRA", ".F/LH400/15MAR/JFK", ".N/0220123456002", ".W/K/2/31"))
    assert msg.tag_numbers == ("0220123456", "0220123457")
    assert msg.weight_kg is None and msg.total_weight_kg == 31.0
    assert msg.exceeds(15.0)  # mean 15.5 kg: one of the two bags is heavier than 15 kg
    assert not msg.exceeds(16.0)
    one_piece_two_tags = parse_bsm(_bsm(".V/1LFRA", ".F/LH400/15MAR/JFK", ".N/0220123456002",
                                        ".W/K/1/12"))
    assert one_piece_two_tags.weight_kg is None


def test_line_endings_envelope_and_framing() -> None:
    crlf = parse_bsm(NOTES_EXAMPLE)
    assert parse_bsm(NOTES_EXAMPLE.replace("\r\n", "\n")).elements == crlf.elements
    assert parse_bsm(NOTES_EXAMPLE.replace("\r\n", "\r\r\n")).elements == crlf.elements
    framed = "\x01QK QLHQ3LH\r\n.PTMAPET 122321\r\n\x02" + NOTES_EXAMPLE + "\x03"
    assert parse_bsm(framed).elements == crlf.elements
    with pytest.raises(BsmError, match="stray carriage return"):
        parse_bsm(NOTES_EXAMPLE.replace(".W/K/1/23\r\n", ".W/K/1/23\r.P/X\r\n"))
    with pytest.raises(BsmError, match="framing"):
        parse_bsm(NOTES_EXAMPLE.replace("JFK", "J\x02FK"))


def test_status_lines() -> None:
    assert parse_bsm(_bsm("DEL", *BASE)).status == "DEL"
    assert parse_bsm(_bsm("CHG", *BASE)).status == "CHG"
    with pytest.raises(BsmError, match=r"^line 2: expected an element"):
        parse_bsm(_bsm("NEW", *BASE))


def test_category_from_table_by_flight_then_airline() -> None:
    table = {"LH400": 2, "DE": 1}
    assert parse_bsm(NOTES_EXAMPLE, categories=table).category == 2
    condor = NOTES_EXAMPLE.replace("LH400", "DE1234")
    assert parse_bsm(condor, categories=table).category == 1
    other = NOTES_EXAMPLE.replace("LH400", "UA961")
    assert parse_bsm(other, categories=table).category == 3
    assert parse_bsm(other, categories=table, default_category=2).category == 2
    assert parse_bsm(other, categories=lambda flight: 1).category == 1
    with pytest.raises(ValueError, match="category"):
        parse_bsm(NOTES_EXAMPLE, categories={"LH400": 4})
    with pytest.raises(ValueError, match="category"):
        parse_bsm_stream(NOTES_EXAMPLE, default_category=0)


# --------------------------------------------------------------------------------------------
# malformed messages

CASES: dict[str, str | None] = {
    # file -> the start of the reason, or None for a file that must parse
    "truncated.bsm": "trailer: missing ENDBSM",
    "missing_endbsm.bsm": "trailer: missing ENDBSM",
    "missing_header.bsm": "header: ",
    "missing_flight.bsm": "element .F/: mandatory element missing",
    "bad_tag.bsm": "element .N/: tag number must be 10 digits",
    "bad_date.bsm": "element .F/: no day 31 in APR",
    "pounds_unit.bsm": None,
    "unknown_weight_unit.bsm": "element .W/: weight indicator must be K",
    "absent_weight.bsm": None,
    "negative_weight.bsm": "element .W/: weight must be > 0",
    "zero_weight.bsm": "element .W/: weight must be > 0",
    "above_cell_limit.bsm": None,
    "non_ascii.bsm": "element .P/: non-ASCII character U+00DC",
    "binary_garbage.bsm": "text: non-ASCII character",
    "duplicated_tag.bsm": "element .N/: duplicated tag number 0220123456",
    "multi_part.bsm": "element .V/: multi-part",
}


def test_every_sample_file_has_an_expectation() -> None:
    assert sorted(p.name for p in MALFORMED.glob("*.bsm")) == sorted(CASES)


@pytest.mark.parametrize("name", sorted(CASES))
def test_malformed_file(name: str) -> None:
    text = _read(MALFORMED / name)
    expected = CASES[name]
    if expected is None:
        assert parse_bsm(text).tag_number == "0220123456"
        return
    with pytest.raises(BsmError) as info:
        parse_bsm(text)
    reason = str(info.value)
    assert reason.startswith(expected), reason
    assert "\n" not in reason and "\r" not in reason
    [result] = parse_bsm_stream(text)  # the stream splitter gives the same verdict
    assert not result.ok and result.reason.startswith(expected.split(":")[0])


@pytest.mark.parametrize(
    ("elements", "expected"),
    [
        ((".F/LH400/15MAR/JFK/Y", ".V/1LFRA", ".N/0220123456001"),
         "element .V/: must be the first element"),
        ((".F/LH400/15MAR/JFK/Y", ".N/0220123456001"), "element .V/: mandatory element missing"),
        (BASE[:2], "element .N/: mandatory element missing"),
        ((*BASE, ".F/LH401/15MAR/JFK/Y"), "element .F/: occurs more than once"),
        ((*BASE, ".W/K/1/20"), "element .W/: occurs more than once"),
        ((*BASE, ".Z/FOO"), "element .Z/: unknown element"),
        ((*BASE, "FOO"), "line 6: expected an element"),
        ((".V/1QFRA", *BASE[1:]), "element .V/: baggage source indicator"),
        ((".V/1LFRANKFURT", *BASE[1:]), "element .V/: expected version digit"),
        ((".V/0LFRA", *BASE[1:]), "element .V/: version must be 1..9"),
        ((BASE[0], ".F/LH400/15MAR/JFK/YY", *BASE[2:]), "element .F/: class of travel"),
        ((BASE[0], ".F/LH400/15MAR/JF/Y", *BASE[2:]), "element .F/: destination"),
        ((BASE[0], ".F/LH40000/15MAR/JFK/Y", *BASE[2:]), "element .F/: flight must be"),
        ((BASE[0], ".F/LH400/1MAR/JFK", *BASE[2:]), "element .F/: date must be DDMMM"),
        ((BASE[0], ".F/LH400/30FEB/JFK", *BASE[2:]), "element .F/: no day 30 in FEB"),
        ((BASE[0], ".F/LH400/15MAR", *BASE[2:]), "element .F/: expected flight/date"),
        ((*BASE[:3], ".I/LH40/15XYZ/FRA"), "element .I/: date must be"),
        ((*BASE[:2], ".N/0220123456000"), "element .N/: tag count must be 001..999"),
        ((*BASE[:2], ".N/0220999999002"), "element .N/: 2 consecutive tags"),
        ((*BASE[:2], ".N/02201234AB001"), "element .N/: tag number must be digits"),
        ((*BASE[:2], ".N/0220123456001", ".N/0220123456001"),
         "element .N/: duplicated tag number 0220123456"),
        ((*BASE[:3], ".W/K/0/12"), "element .W/: number of pieces must be >= 1"),
        ((*BASE[:3], ".W/K"), "element .W/: number of pieces missing"),
        ((*BASE[:3], ".W/K/1/12.25"), "element .W/: weight must be a number"),
        ((*BASE[:3], ".W/K/1/0.0"), "element .W/: weight must be > 0"),
        ((*BASE[:3], ".W/P/1/12"), "element .W/: indicator P"),
        ((*BASE, ".P/1mueller/anna"), "element .P/: expected [count]SURNAME"),
        ((*BASE, ".P/1MUELLER/ANNA\tMRS"), "element .P/: control character U+0009"),
    ],
)
def test_rejections(elements: tuple[str, ...], expected: str) -> None:
    with pytest.raises(BsmError) as info:
        parse_bsm(_bsm(*elements))
    assert str(info.value).startswith(expected), str(info.value)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("", "header: empty message"),
        ("\r\n  \r\n", "header: empty message"),
        (_bsm(*BASE, header="BTM"), "header: a BTM message is not a BSM"),
        (_bsm(*BASE, header="HELLO WORLD"), "header: expected 'BSM'"),
        (_bsm(*BASE).replace("ENDBSM", "ENDPART1"), "trailer: multi-part BSM (ENDPART1)"),
        (_bsm(*BASE) + "REMARK\r\n", "trailer: text after ENDBSM"),
        (_bsm(*BASE).replace("ENDBSM\r\n", "") + _bsm(*BASE), "trailer: missing ENDBSM before"),
        ("BSM\r\n", "trailer: missing ENDBSM (message ends with 'BSM'"),
        ("BSM\r\nENDBSM\r\n", "element .V/: mandatory element missing"),
    ],
)
def test_structure_rejections(text: str, expected: str) -> None:
    with pytest.raises(BsmError) as info:
        parse_bsm(text)
    assert str(info.value).startswith(expected), str(info.value)


def test_error_carries_element_and_reason() -> None:
    with pytest.raises(BsmError) as info:
        parse_bsm(_bsm(*BASE[:3], ".W/K/1/-5"))
    assert info.value.element == "element .W/"
    assert "negative" in info.value.reason
    assert isinstance(info.value, ValueError)


# --------------------------------------------------------------------------------------------
# streams


def test_stream_with_one_bad_message_among_good_ones() -> None:
    good = [encode_bsm(tag_number=f"022012345{i}", flight="LH400", flight_date="15MAR",
                       destination="JFK", weight=5.0 + i) for i in range(3)]
    bad = _read(MALFORMED / "negative_weight.bsm")
    text = good[0] + bad + good[1] + "\r\n" + good[2]
    results = parse_bsm_stream(text)
    assert [r.ok for r in results] == [True, False, True, True]
    assert [r.index for r in results] == [0, 1, 2, 3]
    assert results[1].reason.startswith("element .W/: weight must be > 0")
    assert results[1].message is None and results[1].raw_text == bad
    assert [r.message.weight_kg for r in results if r.message] == [5.0, 6.0, 7.0]
    assert [r.line for r in results] == [1, 7, 15, 22]
    assert "".join(r.raw_text for r in results) == text.replace("\r\n\r\n", "\r\n")


def test_stream_missing_endbsm_does_not_swallow_the_next_message() -> None:
    first = _bsm(*BASE).replace("ENDBSM\r\n", "")
    second = _bsm(".V/1LFRA", ".F/LH400/15MAR/JFK/Y", ".N/0220123457001")
    results = parse_bsm_stream(first + second)
    assert [r.ok for r in results] == [False, True]
    assert results[0].reason.startswith("trailer: missing ENDBSM")
    assert results[1].message.tag_number == "0220123457"


def test_stream_reports_stray_text_and_keeps_neighbours() -> None:
    text = "HELLO\r\n" + NOTES_EXAMPLE + "NOISE 1\r\nNOISE 2\r\n" + NOTES_EXAMPLE + "TAIL\r\n"
    results = parse_bsm_stream(text)
    assert [r.ok for r in results] == [False, True, False, True, False]
    assert all(r.reason.startswith("header: missing 'BSM'") for r in results if not r.ok)
    assert "'NOISE 1'" in results[2].reason
    assert parse_bsm_stream("") == []
    assert parse_bsm_stream("\r\n\r\n") == []


def test_stream_with_type_b_envelopes() -> None:
    framed = "\x01QK QLHQ3LH\r\n.PTMAPET 122321\r\n\x02" + NOTES_EXAMPLE + "\x03"
    results = parse_bsm_stream(framed + framed.replace("0220123456", "0220123457"))
    assert [r.ok for r in results] == [True, True]
    assert [r.message.tag_number for r in results] == ["0220123456", "0220123457"]


# --------------------------------------------------------------------------------------------
# encoding


def test_encode_canonical_text() -> None:
    text = encode_bsm(tag_number="0220123456", flight="LH400", flight_date="15MAR",
                      destination="JFK", weight=23.0, passenger_name="1MUELLER/ANNAMRS")
    assert text == ("BSM\r\n.V/1LFRA\r\n.F/LH400/15MAR/JFK/Y\r\n.N/0220123456001\r\n"
                    ".W/K/1/23\r\n.P/1MUELLER/ANNAMRS\r\nENDBSM\r\n")
    lf = encode_bsm(tag_number="0220123456", flight="LH400", flight_date="15MAR",
                    destination="JFK", weight=7.26, travel_class=None, status="DEL",
                    line_ending="\n")
    assert lf == "BSM\nDEL\n.V/1LFRA\n.F/LH400/15MAR/JFK\n.N/0220123456001\n.W/K/1/7.3\nENDBSM\n"
    no_weight = encode_bsm(tag_number="0220123456", flight="LH400", flight_date="15MAR",
                           destination="JFK", pieces=None)
    assert ".W/" not in no_weight and parse_bsm(no_weight).weight_kg is None
    assert ".W/P/2\r\n" in encode_bsm(tag_number="0220123456", flight="LH400",
                                      flight_date="15MAR", destination="JFK", pieces=2)


@pytest.mark.parametrize(
    ("changes", "expected"),
    [
        ({"tag_number": "12345"}, "element .N/: tag number must be 10 digits, got '12345'"),
        ({"weight": 0.0}, "element .W/: weight must be finite and > 0"),
        ({"weight": 0.04}, "element .W/: weight must be > 0"),
        ({"weight": math.nan}, "element .W/: weight must be finite"),
        ({"weight": 10000.0}, "element .W/: weight must be a number"),
        ({"weight": 5.0, "weight_unit": "G"}, "element .W/: weight unit must be K or L"),
        ({"tag_count": 0}, "element .N/: tag count must be 1..999"),
        ({"flight_date": "15MRZ"}, "element .F/: date must be DDMMM"),
        ({"passenger_name": "1" + "A" * 70}, "element .P/: line longer than 64"),
    ],
)
def test_encode_rejects_invalid_fields(changes: dict[str, object], expected: str) -> None:
    fields: dict[str, object] = {"tag_number": "0220123456", "flight": "LH400",
                                 "flight_date": "15MAR", "destination": "JFK"}
    fields.update(changes)
    with pytest.raises(BsmError) as info:
        encode_bsm(**fields)  # type: ignore[arg-type]
    assert str(info.value).startswith(expected), str(info.value)


_LETTER = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
_DAYS = {"JAN": 31, "FEB": 29, "MAR": 31, "APR": 30, "MAY": 31, "JUN": 30, "JUL": 31,
         "AUG": 31, "SEP": 30, "OCT": 31, "NOV": 30, "DEC": 31}


@st.composite
def _dates(draw: st.DrawFn) -> str:
    month = draw(st.sampled_from(sorted(_DAYS)))
    return f"{draw(st.integers(1, _DAYS[month])):02d}{month}"


@st.composite
def _tags(draw: st.DrawFn) -> tuple[str, int]:
    count = draw(st.integers(1, 999))
    serial = draw(st.integers(0, 1_000_000 - count))
    head = draw(st.from_regex(r"\A[0-9]{4}\Z"))
    return f"{head}{serial:06d}", count


_FLIGHTS = st.from_regex(r"\A([A-Z]{2}|[A-Z][0-9]|[0-9][A-Z]|[A-Z]{3})[0-9]{1,4}[A-Z]?\Z")
_AIRPORTS = st.from_regex(r"\A[A-Z]{3}\Z")
_NAMES = st.from_regex(r"\A[0-9]{0,2}[A-Z][A-Z]{0,14}(/[A-Z]{1,15}){0,2}\Z")


@settings(max_examples=300, deadline=None)
@given(
    tag=_tags(), flight=_FLIGHTS, date=_dates(), destination=_AIRPORTS, airport=_AIRPORTS,
    travel_class=st.none() | st.sampled_from(_LETTER), source=st.sampled_from("LTXR"),
    version=st.integers(1, 9), status=st.sampled_from([None, "CHG", "DEL"]),
    pieces=st.none() | st.integers(1, 999),
    weight_tenths=st.none() | st.integers(1, 99_999), unit=st.sampled_from("KL"),
    name=st.none() | _NAMES, line_ending=st.sampled_from(["\r\n", "\n"]),
)
def test_encode_parse_round_trip(tag: tuple[str, int], flight: str, date: str,
                                 destination: str, airport: str, travel_class: str | None,
                                 source: str, version: int, status: str | None,
                                 pieces: int | None, weight_tenths: int | None, unit: str,
                                 name: str | None, line_ending: str) -> None:
    plate, count = tag
    weight = None if weight_tenths is None else weight_tenths / 10
    text = encode_bsm(tag_number=plate, flight=flight, flight_date=date,
                      destination=destination, tag_count=count, pieces=pieces, weight=weight,
                      weight_unit=unit, travel_class=travel_class, airport=airport,
                      source_indicator=source, version=version, status=status,
                      passenger_name=name, line_ending=line_ending)
    assert text.endswith("ENDBSM" + line_ending)
    assert all(len(line) <= 64 for line in text.split(line_ending))
    msg = parse_bsm(text)
    assert msg.raw_text == text
    assert (msg.flight, msg.flight_date, msg.destination, msg.travel_class) == (
        flight, date, destination, travel_class)
    assert flight.startswith(msg.airline) and 2 <= len(msg.airline) <= 3
    assert (msg.airport, msg.source_indicator, msg.version, msg.status) == (
        airport, source, version, status)
    assert msg.tag_count == count and msg.tag_number == plate
    assert len(set(msg.tag_numbers)) == count
    assert int(msg.tag_numbers[-1][4:]) - int(plate[4:]) == count - 1
    if weight is None:
        assert msg.total_weight is None and msg.weight_kg is None
        assert msg.pieces == pieces and msg.weight_unit == (None if pieces is None else "P")
    else:
        effective_pieces = 1 if pieces is None else pieces
        kg = weight * LB_TO_KG if unit == "L" else weight
        assert (msg.weight_unit, msg.pieces, msg.total_weight) == (unit, effective_pieces,
                                                                   weight)
        assert msg.total_weight_kg == pytest.approx(kg, rel=1e-12)
        single = effective_pieces == 1 and count == 1
        assert msg.weight_kg == (pytest.approx(kg, rel=1e-12) if single else None)
    if name is None:
        assert msg.passenger_name is None and msg.passenger_count is None
    else:
        digits = re.match(r"[0-9]*", name)[0]
        assert msg.passenger_name == name[len(digits):]
        assert msg.passenger_count == (int(digits) if digits else None)


def _never_raises_but_bsm_error(text: str) -> None:
    try:
        msg = parse_bsm(text)
    except BsmError as exc:
        assert str(exc) and "\n" not in str(exc)
    else:
        assert msg.tag_numbers and msg.flight and msg.raw_text == text
    for result in parse_bsm_stream(text):
        assert (result.message is None) != (result.error is None)


@settings(max_examples=500, deadline=None)
@given(st.text())
def test_arbitrary_text_raises_only_bsm_error(text: str) -> None:
    _never_raises_but_bsm_error(text)


@settings(max_examples=500, deadline=None)
@given(st.lists(st.sampled_from(
    ["BSM", "ENDBSM", "DEL", ".V/", ".F/", ".N/", ".W/", ".P/", ".S/", "/", "K", "L", "P",
     "1LFRA", "LH400", "15MAR", "JFK", "0220123456", "001", "-", "0", "23", ".", "\r\n", "\n",
     "\r", " ", "\x01", "\x02", "\x03", "Ä", "ENDPART1", "29FEB", "999999"]), max_size=60))
def test_bsm_like_token_soup_raises_only_bsm_error(tokens: list[str]) -> None:
    _never_raises_but_bsm_error("".join(tokens))


@settings(max_examples=500, deadline=None)
@given(st.data())
def test_mutated_valid_messages_raise_only_bsm_error(data: st.DataObject) -> None:
    text = NOTES_EXAMPLE
    for _ in range(data.draw(st.integers(1, 4))):
        pos = data.draw(st.integers(0, len(text)))
        cut = data.draw(st.integers(0, 3))
        text = text[:pos] + data.draw(st.text(max_size=3)) + text[pos + cut:]
    _never_raises_but_bsm_error(text)
