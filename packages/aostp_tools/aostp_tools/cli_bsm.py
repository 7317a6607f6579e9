"""``aostp bsm``: validate IATA BSM text (``parse FILE|-``) and write one BSM (``encode``).

``aostp bsm parse`` prints every message of the input as a JSON list (rejected ones with
``"valid": false`` and the reason); for each malformed message it prints one line on stderr
and exits with code 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any, TextIO

from aostp_common.bsm import BsmError, encode_bsm, parse_bsm_stream

EXIT_MALFORMED = 2
"""Exit code for malformed input or bad arguments."""


def read_bsm_text(source: str, stdin: Any = None) -> str:
    """The text of file ``source`` (``-`` = stdin), decoded as UTF-8, else Latin-1.

    Bytes are never altered (no newline translation), so non-ASCII input reaches the parser.
    """
    if source == "-":
        stream = stdin if stdin is not None else sys.stdin
        data = stream.buffer.read() if hasattr(stream, "buffer") else stream.read()
    else:
        with open(source, "rb") as handle:
            data = handle.read()
    if isinstance(data, str):
        return data
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _category_table(items: Sequence[str]) -> dict[str, int]:
    table: dict[str, int] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key or value not in ("1", "2", "3"):
            raise ValueError(f"--category must be FLIGHT=1|2|3 (e.g. LH400=2), got {item!r}")
        table[key] = int(value)
    return table


def run_parse(args: argparse.Namespace, stdout: TextIO | None = None,
              stderr: TextIO | None = None, stdin: Any = None) -> int:
    """``aostp bsm parse``: 0 if every message parsed, 2 otherwise."""
    out = stdout or sys.stdout
    err = stderr or sys.stderr
    try:
        categories = _category_table(args.category or [])
        text = read_bsm_text(args.file, stdin)
    except (OSError, ValueError) as exc:
        print(f"aostp bsm parse: error: {exc}", file=err)
        return EXIT_MALFORMED
    results = parse_bsm_stream(text, categories=categories)
    entries: list[dict[str, Any]] = []
    for result in results:
        entry: dict[str, Any] = {"index": result.index, "line": result.line,
                                 "valid": result.ok, "reject_reason": result.reason}
        if result.message is not None:
            entry.update(result.message.to_dict())
        else:
            entry["raw_text"] = result.raw_text
        entries.append(entry)
    json.dump(entries, out, indent=2 if args.pretty else None)
    out.write("\n")
    bad = [r for r in results if not r.ok]
    for result in bad:
        print(f"aostp bsm parse: {args.file}: message {result.index + 1} (line {result.line}): "
              f"{result.reason}", file=err)
    if not results:
        print(f"aostp bsm parse: {args.file}: no BSM found", file=err)
        return EXIT_MALFORMED
    return EXIT_MALFORMED if bad else 0


def run_encode(args: argparse.Namespace, stdout: TextIO | None = None,
               stderr: TextIO | None = None) -> int:
    """``aostp bsm encode``: print one BSM; 2 if the fields do not make a valid BSM."""
    out = stdout or sys.stdout
    err = stderr or sys.stderr
    try:
        text = encode_bsm(
            tag_number=args.tag,
            flight=args.flight,
            flight_date=args.date,
            destination=args.destination,
            tag_count=args.tag_count,
            pieces=args.pieces,
            weight=args.weight_kg,
            weight_unit="K",
            travel_class=args.travel_class or None,
            airport=args.airport,
            status=args.status,
            passenger_name=args.passenger,
            line_ending="\n" if args.lf else "\r\n",
        )
    except BsmError as exc:
        print(f"aostp bsm encode: error: {exc}", file=err)
        return EXIT_MALFORMED
    out.write(text)
    return 0


def register(subparsers: Any) -> None:
    """Add the ``bsm`` subcommand (with ``parse`` and ``encode``) to the ``aostp`` command."""
    parser = subparsers.add_parser(
        "bsm", help="validate and write IATA Baggage Source Messages (RP 1745)",
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    commands = parser.add_subparsers(title="bsm commands", metavar="ACTION")
    parser.set_defaults(func=lambda _args: parser.print_help() or EXIT_MALFORMED)

    parse = commands.add_parser("parse", help="parse BSM text, print the messages as JSON")
    parse.add_argument("file", metavar="FILE", help="file with one or more BSMs, - for stdin")
    parse.add_argument("--category", action="append", metavar="FLIGHT=N",
                       help="bag category 1..3 of a flight or airline (repeatable; default 3)")
    parse.add_argument("--pretty", action="store_true", help="indent the JSON")
    parse.add_argument("--json", action="store_true", help="JSON output (the default)")
    parse.set_defaults(func=run_parse)

    encode = commands.add_parser("encode", help="print one BSM (CR LF line ends)")
    encode.add_argument("--tag", required=True, help="10-digit licence plate, e.g. 0220123456")
    encode.add_argument("--flight", required=True, help="flight, e.g. LH400")
    encode.add_argument("--date", required=True, help="flight date DDMMM, e.g. 15MAR")
    encode.add_argument("--destination", required=True, help="3-letter airport, e.g. JFK")
    encode.add_argument("--weight-kg", type=float, default=None,
                        help="total weight, kg (rounded to 0.1); omitted: .W/P/<pieces>")
    encode.add_argument("--pieces", type=int, default=1, help="checked pieces (default 1)")
    encode.add_argument("--tag-count", type=int, default=1, help="consecutive tags (1)")
    encode.add_argument("--airport", default="FRA", help="sending airport (default FRA)")
    encode.add_argument("--class", dest="travel_class", default="Y",
                        help="class of travel (default Y; '' for none)")
    encode.add_argument("--status", choices=("CHG", "DEL"), default=None,
                        help="change of status (default: new message)")
    encode.add_argument("--passenger", default=None, help=".P/ data, e.g. 1MUELLER/ANNAMRS")
    encode.add_argument("--lf", action="store_true", help="LF line ends instead of CR LF")
    encode.set_defaults(func=run_encode)


def main(argv: Sequence[str] | None = None) -> int:
    """Standalone ``bsm`` command (``python -m aostp_tools.cli_bsm bsm parse FILE``)."""
    parser = argparse.ArgumentParser(prog="aostp")
    register(parser.add_subparsers(metavar="COMMAND"))
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        parser.print_help()
        return EXIT_MALFORMED
    return int(func(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
