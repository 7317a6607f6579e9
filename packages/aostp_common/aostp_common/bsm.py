"""Strict parser and encoder of IATA RP 1745 Baggage Source Messages (BSM), no ROS.

A BSM is Type B teletype text, one element per line::

    BSM                      standard message identifier
    CHG | DEL                optional change of status (absent = new message)
    .V/1LFRA                 version 1, local (L) baggage, airport FRA  (mandatory, first)
    .F/LH400/15MAR/JFK/Y     outbound flight / date DDMMM / destination / class (mandatory)
    .N/0220123456001         10-digit licence plate + 3-digit count of consecutive tags
    .W/K/1/23                unit K (kg) or L (lb), or P (pieces only) / pieces / total weight
    .P/1MUELLER/ANNAMRS      passenger name (optional)
    ENDBSM                   end of message

Other elements (.I/ .O/ .S/ .L/ .E/ .X/ ...) are accepted and kept verbatim. Weights are
stored in kg (1 lb = 0.45359237 kg). A weight above the cell's payload limit is not a parse
error: use :meth:`BaggageSourceMessage.exceeds`. Multi-part messages (``ENDPARTn``) are
rejected. Lines end in CR LF on the wire; the parser also accepts LF (and CR CR LF).
"""

from __future__ import annotations

import calendar
import dataclasses
import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

LB_TO_KG = 0.45359237
"""One avoirdupois pound, kg."""

KNOWN_ELEMENTS = frozenset("VFIONSWPLEXJUBDHQYCTRGM")
"""Element codes of RP 1745 that this parser recognises (``.X/`` lines)."""

SINGLE_ELEMENTS = frozenset("VFWPL")
"""Elements that may occur at most once per message."""

OTHER_MESSAGE_IDS = frozenset({"BTM", "BPM", "BUM", "BNS", "BCM", "BMM", "BRQ"})
"""The other RP 1745 baggage information messages (not BSMs)."""

STATUSES = ("CHG", "DEL")
"""Change-of-status indicators; absent (None) means a new message."""

SOURCE_INDICATORS = "LTXR"
"""Baggage source indicators of .V/: L local, T transfer; X and R also seen in practice."""

DEFAULT_CATEGORY = 3
"""Bag category when the flight is not in the category table: 3 = other scheduled flight."""

MAX_LINE = 64
"""Type B line length limit, characters (enforced by the encoder only)."""

_MONTHS = ("JAN", "FEB", "MAR", "APR", "MAY", "JUN", "JUL", "AUG", "SEP", "OCT", "NOV", "DEC")
_ELEMENT_RE = re.compile(r"^\.([A-Z])/(.*)$")
_V_FIRST_RE = re.compile(r"^([0-9])([A-Z])([A-Z]{3})$")
_PART_RE = re.compile(r"^PART([0-9]{1,2})$")
_FLIGHT_RE = re.compile(r"^(?P<airline>[A-Z]{3}|[A-Z]{2}|[A-Z][0-9]|[0-9][A-Z])"
                        r"(?P<number>[0-9]{1,4})(?P<suffix>[A-Z]?)$")
_DATE_RE = re.compile(r"^([0-9]{2})([A-Z]{3})$")
_AIRPORT_RE = re.compile(r"^[A-Z]{3}$")
_CLASS_RE = re.compile(r"^[A-Z]$")
_WEIGHT_RE = re.compile(r"^[0-9]{1,4}(\.[0-9])?$")
_PIECES_RE = re.compile(r"^[0-9]{1,3}$")
_NAME_RE = re.compile(r"^([0-9]{1,3})?([A-Z][A-Z '\-]*(/[A-Z][A-Z '\-]*)*)$")
_END_PART_RE = re.compile(r"^ENDPART[0-9]{1,2}$")
# Type B envelope before the message: address line(s) (optional priority code + 7-character
# addresses) and the origin line (".SENDER ddhhmm ...").
_ADDRESS_RE = re.compile(r"^(Q[A-Z] )?[A-Z0-9]{7}( [A-Z0-9]{7})*$")
_ORIGIN_RE = re.compile(r"^\.[A-Z0-9]{7}( .*)?$")
_NEWLINE_RE = re.compile(r"\r*\n")

CategoryTable = Mapping[str, int] | Callable[[str], int]
"""Flight (e.g. ``"LH400"``) or airline (``"LH"``) to bag category 1..3, or a function."""


class BsmError(ValueError):
    """A malformed BSM; ``str(err)`` is one line ``"<element>: <reason>"``."""

    def __init__(self, element: str, reason: str) -> None:
        self.element = element
        self.reason = reason
        super().__init__(f"{element}: {reason}")


@dataclass(frozen=True)
class BaggageSourceMessage:
    """One parsed BSM. Weights in kg; ``weight_kg`` is the per-bag weight or None."""

    raw_text: str
    message_type: str  # always "BSM"
    status: str | None  # None (new), "CHG" or "DEL"
    version: int  # data-dictionary version of .V/
    source_indicator: str  # L local, T transfer, X, R
    airport: str  # IATA code of the sending airport (.V/)
    part: int | None  # PARTn of .V/, None if absent
    flight: str  # airline designator + number (+ suffix), e.g. "LH400"
    airline: str  # airline designator, e.g. "LH"
    flight_date: str  # DDMMM, e.g. "15MAR"
    destination: str  # IATA airport code of .F/
    travel_class: str | None  # one letter, None if absent
    tag_numbers: tuple[str, ...]  # every licence plate of the .N/ elements, in order
    weight_unit: str | None  # "K", "L" or "P" (pieces only); None without .W/
    pieces: int | None  # checked pieces of .W/
    total_weight: float | None  # total checked weight in the stated unit (kg or lb)
    total_weight_kg: float | None  # the same in kg
    weight_kg: float | None  # per-bag weight, kg: only for 1 piece under 1 tag
    passenger_count: int | None  # leading count of .P/
    passenger_name: str | None  # "SURNAME/GIVENNAMESTITLE" of .P/
    category: int  # 1 charter, 2 scheduled shuttle, 3 other (not part of the BSM)
    elements: tuple[tuple[str, str], ...]  # every element (code, data) in message order

    @property
    def tag_number(self) -> str:
        """The first (usually only) licence plate."""
        return self.tag_numbers[0]

    @property
    def tag_count(self) -> int:
        """Number of bag tags in the message."""
        return len(self.tag_numbers)

    @property
    def weight_known(self) -> bool:
        """True if the message states the weight of its single bag."""
        return self.weight_kg is not None

    def exceeds(self, limit_kg: float) -> bool:
        """True if some bag of this message certainly weighs more than ``limit_kg`` (kg).

        With one bag that is its weight; with several pieces, their mean weight (the heaviest
        piece weighs at least that). False when no weight is known.
        """
        if self.weight_kg is not None:
            return self.weight_kg > limit_kg
        if self.total_weight_kg is not None and self.pieces:
            return self.total_weight_kg / self.pieces > limit_kg
        return False

    def to_dict(self) -> dict[str, Any]:
        """The fields as JSON-compatible values (tuples become lists)."""
        data = dataclasses.asdict(self)
        data["elements"] = [list(e) for e in self.elements]
        data["tag_numbers"] = list(self.tag_numbers)
        return data


@dataclass(frozen=True)
class ParseResult:
    """One message of a stream: the parsed message or the error, never both."""

    index: int  # 0-based position in the stream
    line: int  # 1-based line of the stream where the message starts
    raw_text: str
    message: BaggageSourceMessage | None
    error: BsmError | None

    @property
    def ok(self) -> bool:
        """True if the message parsed."""
        return self.message is not None

    @property
    def reason(self) -> str:
        """The one-line reason of the rejection; empty if the message parsed."""
        return "" if self.error is None else str(self.error)


# --------------------------------------------------------------------------------------------
# parsing


def _line_element(line: str) -> str:
    match = re.match(r"^\.([A-Z])/", line)
    return f"element .{match[1]}/" if match else "text"


def _check_characters(text: str) -> None:
    """Reject anything but printable ASCII, CR, LF and the SOH/STX/ETX framing."""
    for pos, char in enumerate(text):
        code = ord(char)
        if 0x20 <= code <= 0x7E or char in "\r\n\x01\x02\x03":
            continue
        line_start = text.rfind("\n", 0, pos) + 1
        line_end = text.find("\n", pos)
        line = text[line_start: len(text) if line_end < 0 else line_end]
        lineno = text.count("\n", 0, pos) + 1
        kind = "non-ASCII" if code > 0x7E else "control"
        raise BsmError(
            _line_element(line),
            f"{kind} character U+{code:04X} at line {lineno} column {pos - line_start + 1}",
        )


def _strip_framing(text: str) -> str:
    """Remove Type B framing (SOH first, STX at the start of a line, ETX last), keeping lines."""
    start = len(text) - len(text.lstrip(" \r\n"))
    if text[start:start + 1] == "\x01":
        text = text[:start] + text[start + 1:]
    end = len(text.rstrip(" \r\n"))
    if end and text[end - 1] == "\x03":
        text = text[:end - 1] + text[end:]
    text = re.sub(r"(^|\n)\x02", r"\1", text)
    for char in "\x01\x02\x03":
        if char in text:
            line = text.count("\n", 0, text.index(char)) + 1
            raise BsmError("text", f"misplaced framing character U+{ord(char):04X} "
                                   f"in line {line}")
    return text


def _lines(text: str) -> list[tuple[int, str]]:
    """(1-based line number, content without trailing blanks) of the non-blank lines."""
    out: list[tuple[int, str]] = []
    for number, line in enumerate(_NEWLINE_RE.split(text), start=1):
        if "\r" in line:
            raise BsmError(_line_element(line), f"stray carriage return in line {number}")
        line = line.rstrip(" ")
        if line.strip(" "):
            out.append((number, line))
    return out


def _is_envelope_line(line: str) -> bool:
    return bool(_ADDRESS_RE.match(line) or _ORIGIN_RE.match(line))


Lines = list[tuple[int, str]]


def _split_header_and_trailer(lines: Lines) -> tuple[str | None, Lines]:
    """Check header, optional status line and trailer; return (status, element lines)."""
    if not lines:
        raise BsmError("header", "empty message, expected 'BSM'")
    start = 0
    while start < len(lines) and lines[start][1] != "BSM":
        number, line = lines[start]
        word = line.strip()
        if word in OTHER_MESSAGE_IDS:
            raise BsmError("header", f"a {word} message is not a BSM")
        if not _is_envelope_line(line) or start + 1 == len(lines):
            raise BsmError("header", f"expected 'BSM' as the first line, got {line[:40]!r}")
        start += 1
    body = lines[start + 1:]
    status: str | None = None
    if body and body[0][1] in STATUSES:
        status = body[0][1]
        body = body[1:]
    for i, (number, line) in enumerate(body):
        if line == "BSM":
            raise BsmError("trailer", f"missing ENDBSM before the next 'BSM' at line {number}")
        if _END_PART_RE.match(line):
            raise BsmError("trailer", f"multi-part BSM ({line}) is not supported, "
                                      "expected ENDBSM")
        if line == "ENDBSM":
            if i + 1 < len(body):
                raise BsmError("trailer", f"text after ENDBSM at line {body[i + 1][0]}: "
                                          f"{body[i + 1][1][:40]!r}")
            return status, body[:i]
    last = body[-1][1] if body else (status or "BSM")
    raise BsmError("trailer", f"missing ENDBSM (message ends with {last[:40]!r}: truncated?)")


def _parse_v(data: str) -> tuple[int, str, str, int | None]:
    fields = data.split("/")
    match = _V_FIRST_RE.match(fields[0])
    if not match:
        raise BsmError("element .V/", "expected version digit + source indicator + 3-letter "
                                      f"airport (e.g. '1LFRA'), got {fields[0]!r}")
    version, source, airport = int(match[1]), match[2], match[3]
    if version == 0:
        raise BsmError("element .V/", "version must be 1..9, got 0")
    if source not in SOURCE_INDICATORS:
        raise BsmError("element .V/", f"baggage source indicator must be one of "
                                      f"{', '.join(SOURCE_INDICATORS)}, got {source!r}")
    part: int | None = None
    if len(fields) > 1 and fields[1]:
        part_match = _PART_RE.match(fields[1])
        if not part_match:
            raise BsmError("element .V/", f"part number must be PARTn, got {fields[1]!r}")
        part = int(part_match[1])
        if part != 1:
            raise BsmError("element .V/", f"multi-part BSM (PART{part}) is not supported")
    return version, source, airport, part


def _check_date(date: str, element: str) -> None:
    match = _DATE_RE.match(date)
    if not match or match[2] not in _MONTHS:
        raise BsmError(element, f"date must be DDMMM (e.g. '15MAR'), got {date!r}")
    day, month = int(match[1]), _MONTHS.index(match[2]) + 1
    last_day = 29 if month == 2 else calendar.monthrange(2001, month)[1]
    if not 1 <= day <= last_day:
        raise BsmError(element, f"no day {day} in {match[2]}, got {date!r}")


def _parse_flight(data: str, element: str) -> tuple[str, str, str, str, str | None]:
    fields = data.split("/")
    if len(fields) < 3:
        raise BsmError(element, f"expected flight/date/destination[/class], got {data[:40]!r}")
    if len(fields) > 4:
        raise BsmError(element, f"expected at most 4 fields, got {len(fields)}")
    flight = _FLIGHT_RE.match(fields[0])
    if not flight:
        raise BsmError(element, "flight must be an airline designator + 1-4 digit number "
                                f"(e.g. 'LH400'), got {fields[0]!r}")
    _check_date(fields[1], element)
    if not _AIRPORT_RE.match(fields[2]):
        raise BsmError(element, f"destination must be a 3-letter airport code, "
                                f"got {fields[2]!r}")
    travel_class = fields[3] if len(fields) == 4 and fields[3] else None
    if travel_class is not None and not _CLASS_RE.match(travel_class):
        raise BsmError(element, f"class of travel must be one letter, got {travel_class!r}")
    return fields[0], flight["airline"], fields[1], fields[2], travel_class


def _parse_tags(data: str) -> list[str]:
    if not data.isdigit() or not data.isascii():
        raise BsmError("element .N/", f"tag number must be digits, got {data[:40]!r}")
    if len(data) != 13:
        raise BsmError("element .N/", "tag number must be 10 digits followed by a 3-digit "
                                      f"tag count, got {data!r} ({len(data)} digits)")
    plate, count = data[:10], int(data[10:])
    if count == 0:
        raise BsmError("element .N/", f"tag count must be 001..999, got {data[10:]!r}")
    serial = int(plate[4:])
    if serial + count - 1 > 999_999:
        raise BsmError("element .N/", f"{count} consecutive tags from {plate} overflow the "
                                      "6-digit serial")
    return [f"{plate[:4]}{serial + k:06d}" for k in range(count)]


def _parse_weight(data: str) -> tuple[str, int, float | None]:
    fields = data.split("/")
    unit = fields[0]
    if unit not in ("K", "L", "P"):
        raise BsmError("element .W/", "weight indicator must be K (kg), L (lb) or P (pieces "
                                      f"only), got {unit!r}")
    if len(fields) < 2 or not fields[1]:
        raise BsmError("element .W/", "number of pieces missing")
    if not _PIECES_RE.match(fields[1]):
        raise BsmError("element .W/", f"number of pieces must be 1-3 digits, got {fields[1]!r}")
    pieces = int(fields[1])
    if pieces == 0:
        raise BsmError("element .W/", "number of pieces must be >= 1, got 0")
    text = fields[2] if len(fields) > 2 else ""
    if not text:
        return unit, pieces, None
    if unit == "P":
        raise BsmError("element .W/", f"indicator P (pieces only) has no weight unit, "
                                      f"got weight {text!r}")
    if text.startswith("-"):
        raise BsmError("element .W/", f"weight must be > 0, got negative {text!r}")
    if not _WEIGHT_RE.match(text):
        raise BsmError("element .W/", "weight must be a number of 1-4 digits with at most one "
                                      f"decimal, got {text!r}")
    weight = float(text)
    if weight <= 0.0:
        raise BsmError("element .W/", f"weight must be > 0, got {text!r}")
    return unit, pieces, weight


def _parse_name(data: str) -> tuple[int | None, str]:
    match = _NAME_RE.match(data)
    if not match:
        raise BsmError("element .P/", "expected [count]SURNAME[/GIVENNAMES...] in capital "
                                      f"letters, got {data[:40]!r}")
    return (int(match[1]) if match[1] else None), match[2]


def _check_category(value: Any, source: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value not in (1, 2, 3):
        raise ValueError(f"{source}: bag category must be 1, 2 or 3, got {value!r}")
    return value


def _validate_categories(categories: CategoryTable | None, default_category: int) -> None:
    _check_category(default_category, "default_category")
    if isinstance(categories, Mapping):
        for key, value in categories.items():
            _check_category(value, f"category table entry {key!r}")


def _category(flight: str, airline: str, categories: CategoryTable | None,
              default_category: int) -> int:
    if categories is None:
        return default_category
    if isinstance(categories, Mapping):
        value = categories.get(flight, categories.get(airline, default_category))
        return _check_category(value, f"category of {flight}")
    return _check_category(categories(flight), f"category function for {flight}")


def parse_bsm(text: str, *, categories: CategoryTable | None = None,
              default_category: int = DEFAULT_CATEGORY) -> BaggageSourceMessage:
    """Parse one BSM (``BSM`` ... ``ENDBSM``); raise :class:`BsmError` naming the element.

    ``categories`` maps the flight (``"LH400"``) or its airline (``"LH"``) to the bag
    category 1..3, or is a function of the flight; others get ``default_category``.
    """
    _validate_categories(categories, default_category)
    if not isinstance(text, str):
        raise BsmError("text", f"expected text, got {type(text).__name__}")
    _check_characters(text)
    status, body = _split_header_and_trailer(_lines(_strip_framing(text)))

    elements: list[tuple[str, str]] = []
    for number, line in body:
        match = _ELEMENT_RE.match(line)
        if not match:
            raise BsmError(f"line {number}", f"expected an element '.X/...', got {line[:40]!r}")
        code, data = match[1], match[2]
        if code not in KNOWN_ELEMENTS:
            raise BsmError(f"element .{code}/", "unknown element")
        if code in SINGLE_ELEMENTS and any(c == code for c, _ in elements):
            raise BsmError(f"element .{code}/", "occurs more than once")
        elements.append((code, data))
    if not elements or elements[0][0] != "V":
        if any(code == "V" for code, _ in elements):
            raise BsmError("element .V/", f"must be the first element, found "
                                          f".{elements[0][0]}/ first")
        raise BsmError("element .V/", "mandatory element missing")
    for code in "FN":
        if not any(c == code for c, _ in elements):
            raise BsmError(f"element .{code}/", "mandatory element missing")

    version, source, airport, part = _parse_v(elements[0][1])
    tags: list[str] = []
    flight = airline = date = destination = ""
    travel_class: str | None = None
    unit: str | None = None
    pieces: int | None = None
    total: float | None = None
    passenger_count: int | None = None
    passenger_name: str | None = None
    for code, data in elements[1:]:
        if code == "F":
            flight, airline, date, destination, travel_class = _parse_flight(data, "element .F/")
        elif code in "IO":
            _parse_flight(data, f"element .{code}/")
        elif code == "N":
            for tag in _parse_tags(data):
                if tag in tags:
                    raise BsmError("element .N/", f"duplicated tag number {tag}")
                tags.append(tag)
        elif code == "W":
            unit, pieces, total = _parse_weight(data)
        elif code == "P":
            passenger_count, passenger_name = _parse_name(data)

    total_kg: float | None = None
    if total is not None:
        total_kg = total * LB_TO_KG if unit == "L" else total
    single = pieces == 1 and len(tags) == 1
    return BaggageSourceMessage(
        raw_text=text,
        message_type="BSM",
        status=status,
        version=version,
        source_indicator=source,
        airport=airport,
        part=part,
        flight=flight,
        airline=airline,
        flight_date=date,
        destination=destination,
        travel_class=travel_class,
        tag_numbers=tuple(tags),
        weight_unit=unit,
        pieces=pieces,
        total_weight=total,
        total_weight_kg=total_kg,
        weight_kg=total_kg if single else None,
        passenger_count=passenger_count,
        passenger_name=passenger_name,
        category=_category(flight, airline, categories, default_category),
        elements=tuple(elements),
    )


def _classify(line: str) -> str:
    """'header', 'trailer', 'blank', 'envelope' or 'other' for splitting a stream."""
    content = line.rstrip("\r\n").strip(" \x01\x02\x03")
    if content == "BSM":
        return "header"
    if content == "ENDBSM" or _END_PART_RE.match(content):
        return "trailer"
    if not content:
        return "blank"
    return "envelope" if _is_envelope_line(content) else "other"


def parse_bsm_stream(text: str, *, categories: CategoryTable | None = None,
                     default_category: int = DEFAULT_CATEGORY) -> list[ParseResult]:
    """Split ``text`` into messages (``BSM`` ... ``ENDBSM``) and parse each; never raises
    :class:`BsmError`. Text outside any message is reported as a rejected entry.
    """
    _validate_categories(categories, default_category)
    results: list[ParseResult] = []

    def emit(start: int, end: int, error: BsmError | None = None) -> None:
        while start < end and text[start] == "\x03":  # ETX of the previous frame
            start += 1
        chunk = text[start:end]
        line = text.count("\n", 0, start) + 1
        message: BaggageSourceMessage | None = None
        if error is None:
            try:
                message = parse_bsm(chunk, categories=categories,
                                    default_category=default_category)
            except BsmError as exc:
                error = exc
        results.append(ParseResult(len(results), line, chunk, message, error))

    def stray(start: int, end: int) -> None:
        lines = text[start:end].split("\n")
        first = next((ln for ln in lines if ln.strip(" \x01\x02\x03\r")), lines[0])
        emit(start, end, BsmError("header", "missing 'BSM': text outside BSM ... ENDBSM "
                                            f"starting with {first.rstrip(chr(13))[:40]!r}"))

    message_start: int | None = None
    envelope_start: int | None = None
    stray_start: int | None = None
    stray_end = 0
    for match in re.finditer(r"[^\n]*\n|[^\n]+$", text):
        kind = _classify(match[0])
        if message_start is not None:
            if kind == "header":
                emit(message_start, match.start())
                message_start = match.start()
            elif kind == "trailer":
                emit(message_start, match.end())
                message_start = None
            continue
        if kind == "header":
            if stray_start is not None:
                stray(stray_start, stray_end)
                stray_start = None
            message_start = match.start() if envelope_start is None else envelope_start
            envelope_start = None
        elif kind == "envelope":
            if envelope_start is None:
                envelope_start = match.start()
        elif kind in ("other", "trailer"):
            if stray_start is None:
                stray_start = match.start() if envelope_start is None else envelope_start
            envelope_start = None
            stray_end = match.end()
    if message_start is not None:
        emit(message_start, len(text))
    if stray_start is not None:
        stray(stray_start, stray_end)
    if envelope_start is not None:
        emit(envelope_start, len(text), BsmError("header", "Type B envelope without a BSM"))
    return results


# --------------------------------------------------------------------------------------------
# encoding


def counts_in_flight_statistics(valid: bool, weight_known: bool, weight_kg: Any,
                                max_weight_kg: float) -> bool:
    """Whether a BSM's weight enters a flight's running statistics (the first BSM of its tag
    only; the caller keeps the tags): a valid message with a weight that is a finite number
    in (0, ``max_weight_kg``] [kg] (cell_constants.yaml ``flight_weight_max_kg``). The
    estimator's statistics and the planner's count of the weights they owe it use this one
    rule, so a lockstep wait for the statistics of every counted weight ends."""
    if not (valid and weight_known) or isinstance(weight_kg, bool):
        return False
    try:
        w = float(weight_kg)
    except (TypeError, ValueError):
        return False
    return math.isfinite(w) and 0.0 < w <= max_weight_kg


def format_weight(weight: float) -> str:
    """``weight`` rounded to 0.1 as BSM text: ``23`` or ``23.4``."""
    if not math.isfinite(weight) or weight <= 0.0:
        raise BsmError("element .W/", f"weight must be finite and > 0, got {weight!r}")
    text = f"{round(weight, 1):.1f}"
    return text[:-2] if text.endswith(".0") else text


def encode_bsm(*, tag_number: str, flight: str, flight_date: str, destination: str,
               tag_count: int = 1, pieces: int | None = 1, weight: float | None = None,
               weight_unit: str = "K", travel_class: str | None = "Y", airport: str = "FRA",
               source_indicator: str = "L", version: int = 1, status: str | None = None,
               passenger_name: str | None = None,
               extra_elements: Sequence[tuple[str, str]] = (),
               line_ending: str = "\r\n") -> str:
    """Canonical BSM text; raises :class:`BsmError` if it would not parse.

    ``weight`` is the total weight in ``weight_unit`` (``"K"`` kg or ``"L"`` lb), rounded
    to 0.1. Without a weight, ``pieces`` gives ``.W/P/<pieces>``; ``pieces=None`` and no
    weight omit ``.W/``. ``passenger_name`` is the .P/ data (e.g. ``"1MUELLER/ANNAMRS"``).
    Every line, ENDBSM included, ends in ``line_ending`` (CR LF as on the wire, or LF).
    """
    if line_ending not in ("\r\n", "\n"):
        raise ValueError(f"line_ending must be CR LF or LF, got {line_ending!r}")
    if isinstance(tag_count, bool) or not isinstance(tag_count, int) or not 1 <= tag_count <= 999:
        raise BsmError("element .N/", f"tag count must be 1..999, got {tag_count!r}")
    if not (isinstance(tag_number, str) and re.fullmatch(r"[0-9]{10}", tag_number)):
        raise BsmError("element .N/", f"tag number must be 10 digits, got {tag_number!r}")
    lines = ["BSM"]
    if status is not None:
        lines.append(status)
    lines.append(f".V/{version}{source_indicator}{airport}")
    flight_data = f"{flight}/{flight_date}/{destination}"
    lines.append(f".F/{flight_data}/{travel_class}" if travel_class else f".F/{flight_data}")
    lines.append(f".N/{tag_number}{tag_count:03d}")
    if weight is not None:
        if weight_unit not in ("K", "L"):
            raise BsmError("element .W/", f"weight unit must be K or L, got {weight_unit!r}")
        lines.append(f".W/{weight_unit}/{1 if pieces is None else pieces}/"
                     f"{format_weight(weight)}")
    elif pieces is not None:
        lines.append(f".W/P/{pieces}")
    if passenger_name is not None:
        lines.append(f".P/{passenger_name}")
    lines.extend(f".{code}/{data}" for code, data in extra_elements)
    lines.append("ENDBSM")
    for line in lines:
        if len(line) > MAX_LINE:
            raise BsmError(_line_element(line), f"line longer than {MAX_LINE} characters")
    text = line_ending.join(lines) + line_ending
    parse_bsm(text)
    return text
