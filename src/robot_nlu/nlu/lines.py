"""Parsing a stream of lines, as ``python -m robot_nlu parse`` does: one instruction a line
in, exactly one output line a line out, whatever bytes arrive."""
from __future__ import annotations

import json
from typing import Iterator

# ensure_ascii=False keeps the text readable but leaves these as they are, and str.splitlines()
# (and JavaScript) end a line at each: escaped, every output line is one line to any reader.
_LINE_BREAKS = {0x85: "\\u0085", 0x2028: "\\u2028", 0x2029: "\\u2029"}


def input_lines(binary) -> Iterator[str]:
    r"""The lines of a byte stream as one instruction each: only b"\n" ends a line (a bare \r is
    whitespace inside it; the \r of \r\n is dropped), and bytes that are not UTF-8 become
    U+FFFD, whatever the locale."""
    for raw in binary:
        raw = raw[:-1] if raw.endswith(b"\n") else raw
        raw = raw[:-1] if raw.endswith(b"\r") else raw
        yield raw.decode("utf-8", errors="replace")


def json_line(obj: dict) -> str:
    """``obj`` as one line of UTF-8 JSON."""
    return json.dumps(obj, ensure_ascii=False).translate(_LINE_BREAKS)


def parse_line(parser, text: str) -> tuple[list, dict]:
    """(commands, JSON object) of one line; a line that cannot be parsed still gets its object."""
    try:
        commands = parser.parse(text)
        return commands, {"text": text, "commands": [c.to_json() for c in commands]}
    except ValueError as exc:
        return [], {"text": text, "commands": [], "error": str(exc)}
    except Exception as exc:  # a bug met on one line must not cost the lines after it
        return [], {"text": text, "commands": [], "error": f"internal error: {type(exc).__name__}: {exc}"}
