"""JSON a client sends, parsed within limits: its size in bytes, its nesting depth, its count of items.

json.loads recurses once per nesting level, so `[[[[...]]]]` 100,000 levels deep raises
RecursionError (a crash, not an answer), and a document of millions of items takes seconds and
hundreds of MB before anything can look at it. `load_json` measures the text first, in passes that
run in C (strings blanked by one regular expression, then brackets and commas counted by numpy a
chunk at a time), and refuses what is beyond its `JsonLimits` before json.loads sees it. NaN,
Infinity and numbers too large for a float, which json.loads accepts but JSON does not have, are
refused unless the caller asks for them, and integers of thousands of digits, on which json.loads
raises a ValueError of its own, are refused too.

Every refusal is a `JsonRefused` whose `member` names the top-level object member the fault is in,
where the document is an object, so that a transport can name the request field at fault.
"""
from __future__ import annotations

import itertools
import json
import math
import re
import sys
from dataclasses import dataclass
from functools import cache
from typing import Any

MIB = 1024 * 1024
_STRING = re.compile(r'"[^"\\]*(?:\\.[^"\\]*)*"', re.DOTALL)  # a JSON string, escapes included
_CHUNK = 1 << 20  # structure bytes per numpy pass: bounds the pass's memory, and stops early


@cache
def _byte_tables():
    """(depth step, item count) of each byte value; numpy is imported here, on the first document,
    so that the command-line tools' --help (which list the word formats) stay instant."""
    import numpy as np

    depth_step = np.zeros(256, np.int32)
    depth_step[[ord("["), ord("{")]] = 1
    depth_step[[ord("]"), ord("}")]] = -1
    item = np.zeros(256, np.int32)  # an item: each comma, and each container's first value
    item[[ord(","), ord("["), ord("{")]] = 1
    return depth_step, item


@dataclass(frozen=True)
class JsonLimits:
    """The most one document may be: `max_bytes` of UTF-8, `max_depth` levels of nesting and
    `max_items` array items and object members (an empty array or object counts as one)."""

    max_bytes: int
    max_depth: int
    max_items: int


# An hour of word timings (about 10,000 words) is 1 to 5 MB and 50,000 to 300,000 items in the
# engines' formats (WhisperX with per-character times the most), 4 to 6 levels deep.
WORD_LIMITS = JsonLimits(max_bytes=16 * MIB, max_depth=32, max_items=1_000_000)


class JsonRefused(ValueError):
    """A document that is not JSON or is beyond its limits; `member` is the top-level object member
    the fault is in, where the document is an object and the fault could be placed."""

    def __init__(self, message: str, member: str | None = None) -> None:
        super().__init__(message)
        self.member = member


def load_json(data: str | bytes, limits: JsonLimits, lines: bool = False, allow_nan: bool = False) -> Any:
    """The document in `data` (bytes in UTF-8, -16 or -32, as json.loads reads them), parsed only
    once it is within `limits`. With `lines`, JSON lines (one document a line, as Amazon Polly
    writes them) are read as the list of their documents. With `allow_nan`, NaN, Infinity and
    numbers past a float's range are read as json.loads reads them (Python's json.dump writes them,
    so a speech engine's output may hold them); the caller checks the numbers it uses. Raises
    JsonRefused saying what is wrong."""
    check_size(data, limits)
    text = _decode(data) if isinstance(data, bytes) else data
    structure = _STRING.sub('""', text).encode("utf-8", "replace")  # strings may hold brackets and commas
    what, position, comma = _walk(structure, limits)
    if what == "depth":
        raise JsonRefused(f"nested more than {limits.max_depth} levels deep", _member(text, structure, position, comma))
    if what == "items":
        raise JsonRefused(f"more than {limits.max_items:,} items (array items and object members)",
                          _member(text, structure, position, comma))
    try:
        return _parse(text, lines, allow_nan)
    except _NotANumber as error:
        position = max(structure.find(error.literal.encode()), 0)
        comma = _walk(structure, limits, position)[2]
        raise JsonRefused(str(error), _member(text, structure, position, comma)) from None


def check_size(data: str | bytes, limits: JsonLimits) -> None:
    """JsonRefused where `data` is over `limits.max_bytes` (a str counted as UTF-8)."""
    size = len(data.encode("utf-8", "replace") if isinstance(data, str) else data)
    if size > limits.max_bytes:
        raise JsonRefused(f"{size:,} bytes; the most is {limits.max_bytes:,}")


class _NotANumber(ValueError):
    def __init__(self, message: str, literal: str) -> None:
        super().__init__(message)
        self.literal = literal  # as written, to find where it is


def _decode(data: bytes) -> str:
    try:
        return data.decode(json.detect_encoding(data))
    except UnicodeDecodeError as error:
        raise JsonRefused(f"not UTF-8 text (byte {error.start} is {data[error.start:error.start + 1]!r})") from None


def _walk(structure: bytes, limits: JsonLimits, stop: int | None = None) -> tuple[str | None, int, int]:
    """(the limit first passed: "depth", "items" or None; where, in `structure`; the last comma
    at the top level of an object before there, or -1), walking `structure` up to `stop`."""
    import numpy as np

    depth_step, item = _byte_tables()
    codes = np.frombuffer(structure, np.uint8)
    end = len(codes) if stop is None else stop
    depth, items, comma = 0, 0, -1
    for first in range(0, end, _CHUNK):
        chunk = codes[first:min(first + _CHUNK, end)]
        depths = depth + np.cumsum(depth_step[chunk])
        counts = items + np.cumsum(item[chunk])
        top_commas = np.flatnonzero((chunk == ord(",")) & (depths == 1))
        over = np.flatnonzero((depths > limits.max_depth) | (counts > limits.max_items))
        if over.size:
            at = int(over[0])
            before = top_commas[top_commas < at]
            return ("depth" if depths[at] > limits.max_depth else "items"), first + at, \
                first + int(before[-1]) if before.size else comma
        comma = first + int(top_commas[-1]) if top_commas.size else comma
        depth, items = int(depths[-1]), int(counts[-1])
    return None, end, comma


def _member(text: str, structure: bytes, position: int, comma: int) -> str | None:
    """The key of the top-level object member that `position` (in `structure`) lies in, the one
    after the top-level `comma` (-1: the first member). None where the document is not an object."""
    if not structure.lstrip().startswith(b"{"):
        return None
    key_at = structure.find(b'"', comma + 1 if comma >= 0 else structure.index(b"{"), position + 1)
    if key_at < 0:
        return None
    string_index = structure.count(b'"', 0, key_at) // 2  # every string before it is a blanked '""'
    key = next(itertools.islice(_STRING.finditer(text), string_index, None), None)
    return json.loads(key.group()) if key else None


class _YieldingDecoder:
    """`decoder.decode`, with the document's arrays walked here in Python, to `levels` deep. One C
    call over a whole document holds the GIL for as long as it takes (a second for 16 MB on a busy
    machine), and the server's other threads, its event loop and health probes among them, wait for
    it; between the items walked here the interpreter switches threads. An object inside an array
    (a word, a segment) is a record, parsed by the decoder's C scanner in one short call; objects
    elsewhere (the document, an object's members) are walked, as they may hold the long arrays."""

    def __init__(self, decoder: json.JSONDecoder, levels: int = 4) -> None:
        self.scan_once, self.levels = decoder.scan_once, levels

    def decode(self, text: str) -> Any:
        value, end = self._value(text, _skip_space(text, 0), self.levels, in_array=False)
        end = _skip_space(text, end)
        if end != len(text):
            raise json.JSONDecodeError("Extra data", text, end)
        return value

    def _value(self, text: str, at: int, levels: int, in_array: bool) -> tuple[Any, int]:
        opener = text[at:at + 1]
        if levels == 0 or opener not in ("[", "{") or (opener == "{" and in_array):
            try:
                return self.scan_once(text, at)
            except StopIteration as stop:
                raise json.JSONDecodeError("Expecting value", text, stop.value) from None
        closer, is_object = ("}", True) if opener == "{" else ("]", False)
        items: list[Any] = []
        at = _skip_space(text, at + 1)
        if text[at:at + 1] == closer:
            return ({} if is_object else []), at + 1
        while True:
            if is_object:
                if text[at:at + 1] != '"':
                    raise json.JSONDecodeError("Expecting property name enclosed in double quotes", text, at)
                key, at = json.decoder.scanstring(text, at + 1)
                at = _skip_space(text, at)
                if text[at:at + 1] != ":":
                    raise json.JSONDecodeError("Expecting ':' delimiter", text, at)
                at = _skip_space(text, at + 1)
            value, at = self._value(text, at, levels - 1, in_array=not is_object)
            items.append((key, value) if is_object else value)
            at = _skip_space(text, at)
            if text[at:at + 1] == closer:
                return (dict(items) if is_object else items), at + 1
            if text[at:at + 1] != ",":
                raise json.JSONDecodeError("Expecting ',' delimiter", text, at)
            at = _skip_space(text, at + 1)


_SPACE = re.compile(r"[ \t\n\r]*")


def _skip_space(text: str, at: int) -> int:
    return _SPACE.match(text, at).end()


def _refuse_constant(name: str) -> float:
    raise _NotANumber(f"{name} is not a JSON number; leave the value out or send a finite number", name)


def _finite(literal: str) -> float:
    value = float(literal)
    if not math.isfinite(value):
        raise _NotANumber(f"{literal} is too large for a number", literal)
    return value


def _parse(text: str, lines: bool, allow_nan: bool) -> Any:
    strict = {} if allow_nan else {"parse_constant": _refuse_constant, "parse_float": _finite}
    decode = _YieldingDecoder(json.JSONDecoder(**strict)).decode
    try:
        return decode(text)
    except json.JSONDecodeError as error:
        if not lines or error.msg != "Extra data" or error.lineno == 1:  # not a second document on a later line
            raise JsonRefused(f"invalid JSON at line {error.lineno}, column {error.colno}: {error.msg}") from None
    except _NotANumber:
        raise
    except ValueError:  # int() takes at most sys.get_int_max_str_digits() digits
        raise JsonRefused(f"an integer of more than {sys.get_int_max_str_digits()} digits") from None
    documents = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            documents.append(decode(line))
        except json.JSONDecodeError as error:
            raise JsonRefused(f"invalid JSON lines at line {number}, column {error.colno}: {error.msg}") from None
        except _NotANumber:
            raise
        except ValueError:
            raise JsonRefused(f"an integer of more than {sys.get_int_max_str_digits()} digits "
                              f"at line {number}") from None
    return documents
