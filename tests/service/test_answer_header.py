"""One answer header for every transport (service/header.py), as test_errors.py checks the one error
table: against the real server, every transport carries every header field it can know at that
moment, with the same values as REST's JSON answer for the same request and seed; a live stream
carries the rest in the event the definition gives it; and OpenAPI shows the JSON answer's real shape."""
from __future__ import annotations

import asyncio
import io
import json
import zipfile
from dataclasses import fields

import pytest
import soundfile as sf
from websockets.asyncio.client import connect

from livekit import LiveTimes, live_requests
from service.api.schemas import GenerateOut
from service.grpc_server import pb
from service.header import END, FILE_HEADERS, FRAMES, HEADER, MotionHeader, header_fields
from servicekit import grpc_request, multipart

SEED, SAMPLES = 4, 2
STREAM_ONLY = {"seeds", "styles", "total_frames", "audio_seconds", "frames_skipped"}


@pytest.fixture(scope="module")
def answer(server, speech) -> dict:
    """REST's JSON answer, the reference every other transport is held to."""
    response = server.rest.post("/v1/models/default/generate", **multipart(speech, seed=SEED, num_samples=SAMPLES))
    assert response.status_code == 200, response.text
    return response.json()


def same_request(speech, **fields):
    """The gRPC request of REST's: the same words file (gRPC's Word messages would be a format of their own)."""
    return grpc_request(speech, words=False, words_data=speech.words_json.encode(), seed=SEED, num_samples=SAMPLES,
                        **fields)


def grpc_value(message, name: str):
    value = getattr(message, name)
    if name == "words":
        return [{"word": w.word, "start": w.start, "end": w.end} for w in value]
    return list(value) if not isinstance(value, (str, bytes, bool, int, float)) else value


def assert_carries(message, names, expected: dict) -> None:
    """A gRPC message has each named field, with REST's value."""
    declared = set(message.DESCRIPTOR.fields_by_name)
    for name in names:
        assert name in declared, f"{message.DESCRIPTOR.name} lacks the header field {name!r}"
        assert grpc_value(message, name) == expected[name], name


def test_the_definition_says_when_each_field_comes():
    names = [f.name for f in fields(MotionHeader)]
    assert set(header_fields()) == set(names) - STREAM_ONLY
    assert header_fields(stream=True) == tuple(names)
    live = header_fields(HEADER) + header_fields(FRAMES) + header_fields(END)
    assert sorted(live) == sorted(set(names) - {"total_frames"})  # a live stream's length is its end's `frames`
    assert header_fields(FRAMES) == ("modes",) and "words" in header_fields(END)


def test_rest_json_is_the_definition_and_openapi_shows_it(server, answer):
    assert list(answer) == [*header_fields(), "samples"]
    GenerateOut.model_validate(answer)  # the model OpenAPI shows (extra fields forbidden)
    assert answer["has_words"] and answer["words"] and answer["words_format"] and len(answer["modes"]) > 0
    operation = server.rest.get("/openapi.json").json()["paths"]["/v1/models/{model}/generate"]["post"]
    ref = operation["responses"]["200"]["content"]["application/json"]["schema"]["$ref"]
    schema = server.rest.get("/openapi.json").json()["components"]["schemas"][ref.rsplit("/", 1)[1]]
    assert list(schema["properties"]) == [*header_fields(), "samples"]
    assert set(schema["required"]) == set(schema["properties"]) and schema["additionalProperties"] is False
    for name in header_fields():
        assert schema["properties"][name]["description"]


@pytest.mark.parametrize("answer_format, num_samples", [("bvh", 1), ("bvh", SAMPLES), ("glb", SAMPLES),
                                                        ("vrma", 1)])
def test_rest_files_carry_what_they_cannot_hold_in_headers(server, speech, answer, answer_format, num_samples):
    response = server.rest.post("/v1/models/default/generate", **multipart(
        speech, seed=SEED, num_samples=num_samples, format=answer_format))
    assert response.status_code == 200, response.text
    values = {name: response.headers[header] for name, header in FILE_HEADERS.items()}
    assert values == {"words_format": answer["words_format"], "warnings": json.dumps(answer["warnings"])}
    name = response.headers["content-disposition"].split('filename="')[1].rstrip('"')
    assert name.startswith(f"{answer['model']}-v{answer['version']}-")  # the file's name: model, version, seed
    if num_samples > 1 and answer_format == "bvh":
        assert zipfile.ZipFile(io.BytesIO(response.content)).namelist() == [
            f"{answer['model']}-v{answer['version']}-seed{s['seed']}.bvh" for s in answer["samples"]]


@pytest.mark.parametrize("answer_format", ["json", "bvh"])
def test_grpc_generate_carries_every_answer_field(server, speech, answer, answer_format):
    response = server.stub().Generate(same_request(speech, format=answer_format), timeout=60)
    assert_carries(response, header_fields(), answer)


def test_grpc_stream_header_carries_every_field(server, speech, answer):
    events = list(server.stub().GenerateStream(same_request(speech), timeout=60))
    header = events[0].header
    assert_carries(header, header_fields(), answer)
    frames = len(answer["samples"][0]["frames"])
    assert list(header.seeds) == [s["seed"] for s in answer["samples"]] and header.total_frames == frames
    assert header.audio_seconds == pytest.approx(speech.seconds, abs=1e-3)
    assert all(not event.chunk.modes for event in events if event.WhichOneof("event") == "chunk")  # in the header


def _live_expectations(answer, speech) -> dict:
    """What a live stream of the same speech, its words sent as spoken, knows at each moment."""
    return {**{name: answer[name] for name in header_fields(HEADER) if name not in ("seeds", "styles")},
            "seeds": [s["seed"] for s in answer["samples"]], "styles": [s["style"] for s in answer["samples"]],
            "has_words": True, "words": speech.words,
            "words_format": "live-words", "warnings": [], "audio_seconds": speech.seconds,
            "frames_skipped": 0}  # sent as fast as the server takes it: never behind


def test_grpc_live_carries_each_field_in_its_event(server, speech, answer):
    pcm, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")
    requests = live_requests(pcm, rate, speech.words, LiveTimes(rate), real_time=False, seed=SEED,
                             num_samples=SAMPLES)
    events = list(server.stub().GenerateLive(requests, timeout=60))
    expected = _live_expectations(answer, speech)
    header, status = events[0].header, events[-1].status
    assert_carries(header, header_fields(HEADER), expected)
    later = set(header_fields(FRAMES) + header_fields(END))
    assert not any(grpc_value(header, name) for name in later)  # not known yet: empty
    chunks = [event.chunk for event in events if event.WhichOneof("event") == "chunk"]
    for chunk in chunks:
        assert len(chunk.modes) == len(chunk.frames) and set(chunk.modes) <= {"NS", "SS", "LS"}
    modes = [m for chunk in chunks if chunk.sample == 0 for m in chunk.modes]
    assert len(modes) == status.frames and {"SS", "LS"} & set(modes)
    assert_carries(status, [n for n in header_fields(END) if n != "audio_seconds"], expected)
    assert status.audio_seconds == pytest.approx(speech.seconds, abs=1e-3)


def test_the_websocket_carries_each_field_in_its_event(server, speech, answer):
    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="int16")

    async def stream() -> list[dict]:
        async with connect(f"ws://127.0.0.1:{server.port}/v1/models/default/live") as socket:
            await socket.send(json.dumps({"type": "start", "encoding": "pcm_s16le", "sample_rate": rate,
                                          "seed": SEED, "num_samples": SAMPLES}))
            await socket.send(audio.astype("<i2").tobytes())
            for word in speech.words:
                await socket.send(json.dumps({"type": "word", **word}))
            await socket.send(json.dumps({"type": "end"}))
            return [json.loads(text) async for text in socket]

    messages = asyncio.run(stream())
    expected = _live_expectations(answer, speech)
    header, end = messages[0], messages[-1]
    assert header == {"type": "header", **{name: expected[name] for name in header_fields(HEADER)}}
    chunks = [m for m in messages if m["type"] == "frames"]
    for chunk in chunks:
        assert len(chunk["modes"]) == len(chunk["samples"][0])
    assert sum(len(c["modes"]) for c in chunks) == end["frames"]
    assert {name: end[name] for name in header_fields(END)} == {
        **{name: expected[name] for name in header_fields(END)}, "audio_seconds": pytest.approx(speech.seconds)}
