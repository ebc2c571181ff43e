"""Hostile input for the parse command, and how far its output is from one valid UTF-8 JSON
line per input line: the lines and the check, without running anything."""
from __future__ import annotations

import json
import random

from robot_nlu.evaluation.timing import INSTRUCTIONS

_CONTROL = bytes([b for b in range(0x20) if b != 0x0A] + [0x7F])
_NOT_UTF8 = (b"\xff", b"\xfe", b"\x80", b"\xc3\x28", b"\xe2\x82", b"\xf0\x28\x8c\xbc", b"\xc0\xaf",
             b"\xed\xa0\x80", b"\xf8\x88\x80\x80\x80")
_ODD_CHARS = (0x85, 0x2028, 0x2029, 0xFEFF, 0x200B, 0x202E, 0x0301, 0xFFFD, 0x1F600)


def hostile_lines(count: int, seed: int = 0) -> tuple[list[bytes], dict]:
    r"""(lines without their b"\n", how many of each kind): what has broken `parse` before."""
    rng = random.Random(seed)
    commands = [t for texts in INSTRUCTIONS.values() for t in texts]

    def command() -> bytes:
        return rng.choice(commands).encode()

    def unicode_text() -> bytes:
        ranges = ((0x20, 0x7E), (0xA0, 0x2FFF), (0x3000, 0xD7FF), (0xE000, 0x10FFFF))
        chars = [chr(rng.choice(_ODD_CHARS)) if rng.random() < 0.1 else chr(rng.randint(*rng.choice(ranges)))
                 for _ in range(rng.randint(1, 80))]
        return "".join(chars).encode("utf-8")

    def inserted(piece: bytes) -> bytes:
        text = command()
        i = rng.randint(0, len(text))
        return text[:i] + piece + text[i:]

    kinds = {  # name: (weight, make)
        "command": (10, command),
        "random_unicode": (15, unicode_text),
        "bare_cr": (10, lambda: b"\r".join(rng.choice(commands).encode() for _ in range(rng.randint(2, 3)))),
        "crlf": (5, lambda: command() + b"\r"),
        "nul_and_control": (10, lambda: inserted(bytes(rng.choice(_CONTROL) for _ in range(rng.randint(1, 8))))),
        "only_control": (5, lambda: bytes(rng.choice(_CONTROL) for _ in range(rng.randint(1, 20)))),
        "invalid_utf8": (10, lambda: inserted(rng.choice(_NOT_UTF8))),
        "random_bytes": (5, lambda: bytes(rng.choice([b for b in range(256) if b != 0x0A])
                                         for _ in range(rng.randint(1, 60)))),
        "lone_surrogate_escaped": (5, lambda: inserted(rng.choice((b"\\ud800", b"\\udfff", b"\\ud83d")))),
        "lone_surrogate_bytes": (5, lambda: inserted(chr(rng.randint(0xD800, 0xDFFF)).encode("utf-8", "surrogatepass"))),
        "empty": (5, lambda: b""),
        "whitespace": (3, lambda: bytes(rng.choice(b" \t\r\x0b\x0c") for _ in range(rng.randint(1, 10)))),
        "bom": (2, lambda: b"\xef\xbb\xbf" + command()),
        "many_words": (3, lambda: b" ".join([b"go to the kitchen"] * rng.randint(30, 60))),
        "very_long": (2, lambda: (command() + b" ") * rng.randint(100, 3000)),
    }
    names = list(kinds)
    weights = [kinds[n][0] for n in names]
    lines, made = [], dict.fromkeys(names, 0)
    for _ in range(count):
        name = rng.choices(names, weights)[0]
        lines.append(kinds[name][1]())
        made[name] += 1
    assert not any(b"\n" in line for line in lines)
    return lines, made


def _expected_text(raw: bytes) -> str:
    # What `parse` must echo: the line less the \r of a \r\n, invalid UTF-8 as U+FFFD.
    return (raw[:-1] if raw.endswith(b"\r") else raw).decode("utf-8", errors="replace")


def check_parse_output(lines: list[bytes], out: bytes) -> dict:
    """How far the output of `parse` is from one valid UTF-8 JSON line per input line."""
    rows = out.split(b"\n")
    if rows and rows[-1] == b"":
        rows.pop()
    counts = dict.fromkeys(("invalid_utf8", "invalid_json", "text_mismatch", "internal_errors", "error_lines"), 0)
    for raw, row in zip(lines, rows):
        try:
            text = row.decode("utf-8")
        except UnicodeDecodeError:
            counts["invalid_utf8"] += 1
            continue
        try:
            obj = json.loads(text)
        except ValueError:
            counts["invalid_json"] += 1
            continue
        if not isinstance(obj, dict) or obj.get("text") != _expected_text(raw) or not isinstance(obj.get("commands"), list):
            counts["text_mismatch"] += 1
        error = obj.get("error", "") if isinstance(obj, dict) else ""
        counts["error_lines"] += bool(error)
        counts["internal_errors"] += error.startswith("internal error")
    splitlines = len(out.decode("utf-8", errors="replace").splitlines())
    return {"output_lines": len(rows), "one_line_per_input": len(rows) == len(lines) and splitlines == len(lines),
            "lines_by_str_splitlines": splitlines, **counts}
