"""Parsing a stream of lines, as ``python -m robot_nlu parse`` does: one instruction a line
in, exactly one output line a line out, whatever bytes arrive."""
from __future__ import annotations

import json
from typing import Iterator

from robot_nlu.nlu.limits import MAX_CHARS, STOPPING, preview

# ensure_ascii=False keeps the text readable but leaves these as they are, and str.splitlines()
# (and JavaScript) end a line at each: escaped, every output line is one line to any reader.
_LINE_BREAKS = {0x85: "\\u0085", 0x2028: "\\u2028", 0x2029: "\\u2029"}


# Bytes of one input line kept, and echoed whole with its error: far more than an
# instruction's 4,000 characters. A longer line is read on in chunks and dropped, so that a
# 10 GB line without a newline costs no more memory than this, and is echoed as a prefix.
MAX_LINE_BYTES = 1 << 20


class LongLine(str):
    """The first ``MAX_LINE_BYTES`` of a longer line, and how many bytes the whole line had."""
    size: int = 0


def input_lines(binary) -> Iterator[str]:
    r"""The lines of a byte stream as one instruction each: only b"\n" ends a line (a bare \r is
    whitespace inside it; the \r of \r\n is dropped), and bytes that are not UTF-8 become
    U+FFFD, whatever the locale. A line longer than ``MAX_LINE_BYTES`` is a ``LongLine``."""
    while True:
        raw = binary.readline(MAX_LINE_BYTES + 1)
        if not raw:
            return
        size = len(raw)
        if size > MAX_LINE_BYTES and not raw.endswith(b"\n"):
            rest = raw
            while rest and not rest.endswith(b"\n"):
                rest = binary.readline(1 << 20)
                size += len(rest)
            line = LongLine(raw[:MAX_LINE_BYTES].decode("utf-8", errors="replace"))
            line.size = size - rest.endswith(b"\n")
            yield line
            continue
        raw = raw[:-1] if raw.endswith(b"\n") else raw
        raw = raw[:-1] if raw.endswith(b"\r") else raw
        yield raw.decode("utf-8", errors="replace")


def json_line(obj: dict) -> str:
    """``obj`` as one line of UTF-8 JSON."""
    return json.dumps(obj, ensure_ascii=False).translate(_LINE_BREAKS)


def parse_line(parser, text: str) -> tuple[list, dict]:
    """(commands, JSON object) of one line; a line that cannot be parsed still gets its object."""
    if isinstance(text, LongLine):
        return [], {"text": preview(text), "commands": [],
                    "error": f"instruction too long: {text.size} bytes (limit {MAX_CHARS} characters)"}
    try:
        commands = parser.parse(text)
        return commands, {"text": text, "commands": [c.to_json() for c in commands]}
    except ValueError as exc:
        return [], {"text": text, "commands": [], "error": str(exc)}
    except STOPPING:
        raise
    # A bug met on one line, or native code's BaseException (a Rust panic in the tokenizer),
    # must not cost the lines after it.
    except BaseException as exc:  # noqa: B036
        return [], {"text": text, "commands": [], "error": f"internal error: {type(exc).__name__}: {exc}"}
