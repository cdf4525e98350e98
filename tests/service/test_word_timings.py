"""Word timings as engines write them, and plain transcripts, over REST and gRPC on a real server:
what was read and repaired is in the answer; what cannot be right is a 400 naming the word."""
from __future__ import annotations

import base64
import json

import grpc
import pytest

from servicekit import SPEECH, grpc_request

ENGINE_FILES = [("polly", "polly_speech_marks.jsonl"), ("aws-transcribe", "aws_transcribe.json"),
                ("azure", "azure_detailed.json"), ("deepgram", "deepgram.json"), ("assemblyai", "assemblyai.json"),
                ("assemblyai", "assemblyai_words.json"),  # its `words` alone, without the transcript around them
                ("elevenlabs", "elevenlabs_with_timestamps.json"), ("whisperx", "whisperx.json")]
TRANSCRIPT = "Hello there. Goodbye, my friend, see you tomorrow!"


def in_milliseconds(speech) -> list[dict]:
    """The fixture's words as a bare list in milliseconds (AssemblyAI's words, many TTS engines)."""
    return [{"word": w["word"], "start": round(w["start"] * 1000), "end": round(w["end"] * 1000)} for w in speech.words]


def post(server, speech, words: bytes | None = None, name: str = "words.json", **fields):
    files = {"audio": ("speech.wav", speech.wav, "audio/wav")}
    if words is not None:
        files["words"] = (name, words, "application/octet-stream")
    return server.rest.post("/v1/models/default/generate", files=files,
                            data={k: str(v) for k, v in {"seed": 1, **fields}.items()})


@pytest.mark.parametrize("words_format, name", ENGINE_FILES)
def test_each_engine_file_is_read_and_named(server, speech, words_format, name):
    response = post(server, speech, (SPEECH / "words" / name).read_bytes(), name)
    assert response.status_code == 200, response.text
    body = response.json()
    assert (body["has_words"], body["words_format"], body["warnings"]) == (True, words_format, [])
    assert [round(w["start"], 3) for w in body["words"]] == [round(w["start"], 3) for w in speech.words]


def test_repairs_are_reported_in_the_json_and_the_bvh_header(server, speech):
    words = speech.words
    words[1] = {**words[1], "end": words[1]["start"]}  # zero length, as Whisper writes " I"
    words[-1] = {**words[-1], "end": speech.seconds + 0.2}  # past the audio's end
    body = post(server, speech, json.dumps(words).encode()).json()
    assert body["words_format"] == "json-seconds"
    assert [line.split(":")[0] for line in body["warnings"]] == [
        f"clipped 1 word to the audio's end at {speech.seconds:.2f} s (the furthest reached 0.20 s past it)",
        "gave 1 word of zero length time shared with their neighbours"]
    bvh = post(server, speech, json.dumps(words).encode(), format="bvh")
    assert bvh.status_code == 200 and bvh.headers["x-words-format"] == "json-seconds"
    assert json.loads(bvh.headers["x-word-timing-warnings"]) == body["warnings"]


def test_milliseconds_are_read_when_named(server, speech):
    in_ms = in_milliseconds(speech)
    named = post(server, speech, json.dumps(in_ms).encode(), words_format="json-milliseconds")
    assert named.status_code == 200, named.text
    refused = post(server, speech, json.dumps(in_ms).encode())
    assert refused.status_code == 400
    assert refused.json()["field"] == "words" and "words_format=json-milliseconds" in refused.json()["detail"]


@pytest.mark.parametrize("fields, field, detail", [
    ({"words_format": "srt"}, "words_format", "'srt' is not one of"),
    ({"transcript": TRANSCRIPT}, "transcript", "not both"),
])
def test_field_mistakes_name_the_field(server, speech, fields, field, detail):
    response = post(server, speech, speech.words_json.encode(), **fields)
    assert response.status_code == 400 and response.json()["field"] == field and detail in response.json()["detail"]


def test_a_word_far_past_the_audio_is_refused_naming_it(server, speech):
    words = speech.words
    words[3] = {**words[3], "end": 9.8}
    response = post(server, speech, json.dumps(words).encode())
    assert response.status_code == 400
    assert response.json()["detail"] == (f"word timings (words[3]): word 3 ('my') ends at 9.80 s, after the audio "
                                         f"ends at {speech.seconds:.2f} s")


def test_a_transcript_is_aligned_to_the_audio(server, speech):
    response = post(server, speech, transcript=TRANSCRIPT)
    assert response.status_code == 200, response.text
    body = response.json()
    assert (body["has_words"], body["words_format"], body["warnings"]) == (True, "transcript", [])
    assert [w["word"] for w in body["words"]][:3] == ["Hello", "there.", "Goodbye,"]
    starts = [w["start"] for w in body["words"]]
    assert all(abs(a - w["start"]) < 0.2 for a, w in zip(starts, speech.words))


def test_a_json_body_takes_a_transcript_and_a_words_format(server, speech):
    audio = base64.b64encode(speech.wav).decode()
    aligned = server.rest.post("/v1/models/default/generate", json={"audio_base64": audio, "transcript": TRANSCRIPT})
    assert aligned.status_code == 200 and aligned.json()["words_format"] == "transcript"
    in_ms = in_milliseconds(speech)
    named = server.rest.post("/v1/models/default/generate",
                             json={"audio_base64": audio, "words": in_ms, "words_format": "json-milliseconds"})
    assert named.status_code == 200 and named.json()["words_format"] == "json-milliseconds"


@pytest.mark.parametrize("words_format, name", ENGINE_FILES)
def test_each_engine_file_over_grpc(server, speech, words_format, name):
    response = server.stub().Generate(grpc_request(speech, words=False, seed=1,
                                                   words_data=(SPEECH / "words" / name).read_bytes()))
    assert (response.has_words, response.words_format, list(response.warnings)) == (True, words_format, [])


def test_grpc_words_data_transcript_and_warnings(server, speech):
    stub = server.stub()
    polly = (SPEECH / "words" / "polly_speech_marks.jsonl").read_bytes()
    response = stub.Generate(grpc_request(speech, words=False, seed=1, words_data=polly))
    assert (response.has_words, response.words_format, list(response.warnings)) == (True, "polly", [])
    zero = speech.words
    zero[1] = {**zero[1], "end": zero[1]["start"]}
    events = list(stub.GenerateStream(grpc_request(speech, words=False, seed=1, chunk_frames=50,
                                                   words_data=json.dumps(zero).encode())))
    header = events[0].header
    assert header.words_format == "json-seconds" and len(header.warnings) == 1
    assert "zero length" in header.warnings[0]
    aligned = stub.Generate(grpc_request(speech, words=False, seed=1, transcript=TRANSCRIPT))
    assert aligned.words_format == "transcript" and aligned.has_words
    in_ms = json.dumps(in_milliseconds(speech)).encode()
    named = stub.Generate(grpc_request(speech, words=False, seed=1, words_data=in_ms, words_format="json-milliseconds"))
    assert named.words_format == "json-milliseconds" and list(named.warnings) == []
    with pytest.raises(grpc.RpcError) as caught:
        stub.Generate(grpc_request(speech, seed=1, words_data=polly))
    assert caught.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "words_data" in caught.value.details()
