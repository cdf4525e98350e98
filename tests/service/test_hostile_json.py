"""Hostile JSON into every JSON field and message a client sends, over every transport, against the
real server: REST's `words` (a file and a text field), the JSON body (its `words` as text and as a
structure, and the body itself), the live WebSocket's start and word messages, and gRPC's
`words_data` (Generate and GenerateStream). Each answer is a 4xx / INVALID_ARGUMENT naming the
field and saying what is wrong, nothing is logged as an error, and the server stays ready."""
from __future__ import annotations

import asyncio
import base64
import json
import logging
import time

import grpc
import numpy as np
import pytest
from livekit import last_answer
from servicekit import grpc_request

DEEP = "[" * 100_000 + "]" * 100_000  # json.loads raises RecursionError on it
# document: (its bytes, what the answer's detail says)
DOCUMENTS = {
    "deep nesting": (DEEP.encode(), "nested more than 32 levels deep"),
    "a deep object": (('{"a": ' * 20_000 + "1" + "}" * 20_000).encode(), "nested more than 32 levels deep"),
    "a huge array": (("[" + "0," * 1_100_000 + "0]").encode(), "more than 1,000,000 items"),
    "a huge string": (('"' + "x" * (17 * 1024 * 1024) + '"').encode(), "bytes; the most is 16,777,216"),
    # the issue's: 400,000 one-letter words for a few seconds of audio, 25 MB
    "400,000 words": (json.dumps([{"word": "a", "start": i * 1e-5, "end": (i + 1) * 1e-5} for i in range(400_000)])
                      .encode(), "bytes; the most is 16,777,216"),
    "wrong types": (b'[{"word": 5, "start": "soon", "end": null}]', "has no 'word' or 'text' string"),
    "not a list of words": (b"[1, 2, 3]", "expected a JSON list of word objects"),
    "NaN and Infinity": (b'[{"word": "a", "start": NaN, "end": Infinity}]', "not a number"),
    "truncated": (b'[{"word": "a", "start": 0.1', "invalid JSON at line 1"),
    "not UTF-8": (b'[{"word": "\xc3\x28", "start": 0.1, "end": 0.2}]', "not UTF-8"),
}


def too_many_words(seconds: float) -> bytes:
    """Word timings that parse and are in order, but 30 words a second: no speech is that fast."""
    count = int(seconds * 30)
    return json.dumps([{"word": "a", "start": i / 30, "end": (i + 1) / 30} for i in range(count)]).encode()


@pytest.fixture(scope="module")
def documents(speech) -> dict[str, tuple[bytes, str]]:
    return {**DOCUMENTS, "more words than the audio holds": (too_many_words(speech.seconds), "more than 20 a second")}


@pytest.fixture(autouse=True)
def no_errors_logged(caplog):
    """A client's mistake is not the server's error: nothing at ERROR (a traceback) in the log."""
    caplog.set_level(logging.WARNING)
    yield
    assert [r.getMessage() for r in caplog.records if r.levelno >= logging.ERROR] == []


def _check(response, field: str | tuple[str, ...], detail: str) -> None:
    assert 400 <= response.status_code < 500, response.text[:500]
    body = response.json()
    assert body["error"] == "invalid_input" and body["field"] in ((field,) if isinstance(field, str) else field), body
    assert detail in body["detail"], body


def _generate(server, **kwargs):
    return server.rest.post("/v1/models/default/generate", **kwargs)


def test_rest_multipart_words(server, speech, documents):
    for name, (document, detail) in documents.items():
        started = time.perf_counter()
        as_file = _generate(server, files={"audio": ("a.wav", speech.wav), "words": ("w.json", document)})
        _check(as_file, "words", detail)
        # a part without a file name is a text field, which starlette decodes with U+FFFD for bad bytes
        as_text = _generate(server, files={"audio": ("a.wav", speech.wav), "words": (None, document)})
        if name == "not UTF-8":
            assert as_text.status_code == 200
        else:
            _check(as_text, "words", detail)
        assert time.perf_counter() - started < 10, name  # refused in seconds, not minutes


# what the JSON body's own limits find first where `words` is a structure inside it (the body is
# strict JSON: NaN is refused there, and the 400,000 words' items before they are counted as bytes)
EMBEDDED = {"NaN and Infinity": "NaN is not a JSON number", "400,000 words": "more than 1,000,000 items"}


def test_rest_json_body(server, speech, documents):
    audio = base64.b64encode(speech.wav).decode()
    for name, (document, detail) in documents.items():
        if name != "not UTF-8":  # a JSON string holds text only
            text = {"audio_base64": audio, "words": document.decode()}
            _check(_generate(server, json=text), "words", detail)
        body = b'{"audio_base64": "' + audio.encode() + b'", "words": ' + document + b"}"
        response = _generate(server, content=body, headers={"content-type": "application/json"})
        whole = name in ("truncated", "not UTF-8")  # the body itself is not JSON then
        _check(response, "body" if whole else "words", "" if whole else EMBEDDED.get(name, detail))
        _check(_generate(server, content=document, headers={"content-type": "application/json"}),
               ("body", "audio_base64"), "")


WEBSOCKET_MAX_BYTES = 16 * 1024 * 1024  # uvicorn's ws_max_size: a message above it never reaches the route
LIVE_START = json.dumps({"type": "start", "encoding": "pcm_s16le", "sample_rate": 16000})


def test_websocket_messages(server, documents):
    for name, (document, _) in documents.items():
        if name == "not UTF-8":  # a text message is UTF-8 by the protocol; the client cannot send it
            continue
        text = document.decode()
        small = len(text) <= 64 * 1024
        for messages, field in (((text,), "message"),
                                ((LIVE_START, '{"type": "word", "start": 0.1, "end": 0.2, "word": ' + text + "}"),
                                 "word" if small and name != "truncated" else "message")):
            answer, code = asyncio.run(last_answer(server, *messages))
            if len(messages[-1]) > WEBSOCKET_MAX_BYTES:  # the WebSocket protocol's own answer: message too big
                assert code == 1009 and (answer is None or answer["type"] == "header"), name
                continue
            assert answer["type"] == "error" and answer["error"] == "invalid_input", (name, answer)
            assert answer["field"] in (field, "type"), (name, answer)  # "type": valid JSON, but no start message
            assert code == 4400, (name, code)


def test_websocket_words_faster_than_speech(server):
    words = [json.dumps({"type": "word", "word": "a", "start": 0.0, "end": 0.05}) for _ in range(30)]
    answer, code = asyncio.run(last_answer(server, LIVE_START, *words))
    assert (answer["field"], code) == ("word", 4400) and "more than 20 a second" in answer["detail"], answer


def test_grpc_words_data(server, speech, documents):
    stub = server.stub()
    for name, (document, detail) in documents.items():
        for call in (stub.Generate, lambda request: list(stub.GenerateStream(request))):
            with pytest.raises(grpc.RpcError) as caught:
                call(grpc_request(speech, words=False, words_data=document))
            error = caught.value
            assert error.code() == grpc.StatusCode.INVALID_ARGUMENT, (name, error.details())
            assert dict(error.trailing_metadata())["bodyformer-field"] == "words", name
            assert detail in error.details(), (name, error.details())


def test_the_server_stays_ready_and_answers(server, speech):
    for document, _ in DOCUMENTS.values():  # once more, all at once
        _generate(server, files={"audio": ("a.wav", speech.wav), "words": ("w.json", document)})
    assert server.rest.get("/v2/health/ready").status_code == 200
    answer = _generate(server, files={"audio": ("a.wav", speech.wav), "words": ("w.json", speech.words_json)},
                       data={"seed": "1"})
    assert answer.status_code == 200 and answer.json()["words_format"] == "json-seconds"


def test_a_words_document_at_the_limits_does_not_stall_the_health_probes(server, speech):
    """The largest words document every limit admits takes seconds to parse; it is parsed off the
    event loop, so the liveness probe keeps answering meanwhile (an orchestrator would otherwise
    restart a server that is only busy)."""
    import threading

    document = json.dumps([{"word": "a", "start": 0.1, "end": 0.2}] * 200_000, separators=(",", ":")).encode()
    done, took = threading.Event(), []

    def send():
        started = time.perf_counter()
        _check(_generate(server, files={"audio": ("a.wav", speech.wav), "words": ("w.json", document)}),
               "words", "more than 20 a second")
        took.append(time.perf_counter() - started)
        done.set()

    sender = threading.Thread(target=send)
    sender.start()
    answered = []
    while not done.is_set():
        assert server.rest.get("/v2/health/live").status_code == 200
        answered.append(time.perf_counter())
        time.sleep(0.02)
    sender.join()
    gaps = np.diff(answered) if len(answered) > 1 else np.array([took[0]])
    assert took[0] > 0.5, "the document parsed too fast to tell"
    assert gaps.max() < 0.5 * took[0], (gaps.max(), took[0])
