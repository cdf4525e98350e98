"""JSON from clients, measured before it is parsed: what is beyond the limits is refused at once,
naming the top-level member it is in; what is within them reads as json.loads reads it."""
from __future__ import annotations

import json
import time

import pytest

from bodyformer.speech.bounded_json import WORD_LIMITS, JsonLimits, JsonRefused, load_json

SMALL = JsonLimits(max_bytes=1000, max_depth=4, max_items=20)


def refused(data, limits=SMALL, **kwargs) -> JsonRefused:
    with pytest.raises(JsonRefused) as caught:
        load_json(data, limits, **kwargs)
    return caught.value


@pytest.mark.parametrize("document", [
    {"a": [1, 2.5, "x"], "b": {"c": None, "d": True}}, [[[["four levels"]]]], "text", 3, [], {},
    {"brackets in strings": "[[[[[[[[{{{{,,,,,,,,,,,,,,,,,,,,,,", "escaped": "\"[[[[[\\\"[[[["},
])
def test_what_is_within_the_limits_reads_as_json_loads_reads_it(document):
    text = json.dumps(document)
    assert load_json(text, SMALL) == json.loads(text)
    assert load_json(text.encode("utf-16"), SMALL) == json.loads(text)  # bytes: as json.loads detects them


def test_depth_items_and_size_are_refused_naming_the_member():
    assert str(refused("[[[[[]]]]]")) == "nested more than 4 levels deep"
    deep = refused('{"a": "[[[[[[", "b": [1, {"x": ","}], "c": [[[[[]]]]], "d": 1}')
    assert (str(deep), deep.member) == ("nested more than 4 levels deep", "c")
    many = refused(json.dumps({"seed": 1, "wörds": list(range(30))}))
    assert many.member == "wörds" and "more than 20 items" in str(many)
    assert str(refused("[" + "1," * 600 + "1]")) == "1,203 bytes; the most is 1,000"
    assert str(refused("[" + '"é",' * 200 + "1]")).startswith("1,003 bytes")  # 803 characters


def test_hostile_documents_are_refused_quickly():
    started = time.perf_counter()
    assert "nested more than 32" in str(refused("[" * 100_000 + "]" * 100_000, WORD_LIMITS))
    assert "more than 1,000,000 items" in str(refused("[" + "0," * 2_000_000 + "0]", WORD_LIMITS))
    assert "bytes; the most is" in str(refused(json.dumps([{"word": "a", "start": 0, "end": 1}] * 600_000),
                                               WORD_LIMITS))
    assert time.perf_counter() - started < 10  # json.loads would crash on the first (RecursionError)


def test_numbers_json_does_not_have():
    constant = refused('{"seed": 1, "temperature": NaN}')
    assert constant.member == "temperature" and str(constant).startswith("NaN is not a JSON number")
    assert refused('{"x": [1e999]}').member == "x"
    assert "-Infinity" in str(refused("[-Infinity]"))
    assert "more than 4300 digits" in str(refused("[" + "1" * 5000 + "]", WORD_LIMITS))
    nan = load_json('[NaN, 1e999]', SMALL, allow_nan=True)  # what Python's json.dump writes
    assert nan[0] != nan[0] and nan[1] == float("inf")


def test_text_that_is_not_json():
    assert str(refused('[{"a": 1')).startswith("invalid JSON at line 1")
    assert str(refused(b'["\xff"]')) == "not UTF-8 text (byte 2 is b'\\xff')"
    assert load_json('{"a": 1}\n{"a": 2}\n', SMALL, lines=True) == [{"a": 1}, {"a": 2}]
    assert "Extra data" in str(refused('{"a": 1}\n{"a": 2}\n'))
