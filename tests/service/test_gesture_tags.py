"""Gesture tags end to end: a real server over a store holding a version with gesture tags (demo) and
one without (plain), real espeak-ng speech; every transport carries a word's tag in and echoes it out,
and a tagged word hears its class's direction."""
from __future__ import annotations

import asyncio
import io
import json

import grpc
import numpy as np
import pytest
import soundfile as sf

from bodyformer.constants import N_MELS, WORD_DIM
from bodyformer.data.lexicon import GESTURE_CLASSES
from bodyformer.export.version_dir import add_gesture_tags
from bodyformer.runtime.model import GestureModel
from bodyformer.speech.gesture_tags import GestureTags
from bodyformer.speech.mel import frame_span
from bodyformer.speech.words import Word
from livekit import collect, last_answer
from servicekit import MODEL, export_model, multipart

PLAIN = "plain"  # a version without gesture tags
TAGS = GestureTags(GESTURE_CLASSES, np.random.default_rng(1).standard_normal((len(GESTURE_CLASSES), WORD_DIM))
                   .astype(np.float32), np.full(WORD_DIM, 0.25, np.float32))


@pytest.fixture(scope="module")
def tagged_store(tmp_path_factory):
    store = tmp_path_factory.mktemp("tagged_store")
    add_gesture_tags(export_model(store), TAGS)
    export_model(store, PLAIN)
    return store


@pytest.fixture(scope="module")
def tagged_server(tagged_store):
    from servicekit import LiveServer, settings_for

    live = LiveServer(settings_for(tagged_store))
    live.wait_ready()
    yield live
    live.stop()


def tagged_words(speech, **tags: str) -> list[dict]:
    """The fixture's words, word i tagged tags[f"w{i}"]."""
    return [{**w, **({"gesture": tags[f"w{i}"]} if f"w{i}" in tags else {})} for i, w in enumerate(speech.words)]


def test_a_tagged_word_hears_its_class_direction(tagged_store, speech):
    model = GestureModel(tagged_store / MODEL / "1")
    model.load()
    audio, rate = sf.read(io.BytesIO(speech.wav), dtype="float32")
    words = [Word(w["word"], w["start"], w["end"]) for w in speech.words]
    words[0] = Word(words[0].word, words[0].start, words[0].end, "wave")
    words[3] = Word(words[3].word, words[3].start, words[3].end, "none")
    features = model.features(audio, words).features
    plain = model.features(audio, [Word(w.word, w.start, w.end) for w in words]).features
    for index, gesture in ((0, "wave"), (3, "none")):
        first, stop = frame_span(words[index].start, words[index].end, model.manifest.fps, len(features))
        assert stop > first
        np.testing.assert_array_equal(features[first:stop, N_MELS:], np.tile(TAGS.vector(gesture), (stop - first, 1)))
    first, stop = frame_span(words[1].start, words[1].end, model.manifest.fps, len(features))
    np.testing.assert_array_equal(features[first:stop], plain[first:stop])  # an untagged word keeps its own vector


def test_the_model_lists_its_gestures(tagged_server):
    assert tagged_server.rest.get(f"/v1/models/{MODEL}").json()["gestures"] == list(GESTURE_CLASSES)
    assert tagged_server.rest.get(f"/v1/models/{PLAIN}").json()["gestures"] == []
    from service.grpc_server import pb
    assert list(tagged_server.stub().GetModel(pb.GetModelRequest(model=MODEL)).gestures) == list(GESTURE_CLASSES)


@pytest.mark.parametrize("words_format, scale", [("json-seconds", 1), ("json-milliseconds", 1000)])
def test_rest_words_carry_tags_and_the_answer_echoes_them(tagged_server, speech, words_format, scale):
    words = [{**w, "start": w["start"] * scale, "end": w["end"] * scale} for w in tagged_words(speech, w0="wave", w2="Guide")]
    request = multipart(speech, words=False, seed=3, words_format=words_format)
    request["files"]["words"] = ("words.json", json.dumps(words).encode(), "application/json")
    answer = tagged_server.rest.post(f"/v1/models/{MODEL}/generate", **request)
    assert answer.status_code == 200, answer.text
    echoed = answer.json()["words"]
    assert [w.get("gesture") for w in echoed] == ["wave", None, "guide"] + [None] * (len(echoed) - 3)


def test_a_tag_changes_the_motion(tagged_server, speech):
    def frames(words):
        request = multipart(speech, words=False, seed=5)
        request["files"]["words"] = ("words.json", json.dumps(words).encode(), "application/json")
        return np.array(tagged_server.rest.post(f"/v1/models/{MODEL}/generate", **request).json()["samples"][0]["frames"])

    assert not np.allclose(frames(tagged_words(speech, w0="bow")), frames(speech.words))


def test_an_unknown_class_is_refused_with_the_classes(tagged_server, speech):
    request = multipart(speech, words=False)
    request["files"]["words"] = ("words.json", json.dumps(tagged_words(speech, w1="dance")).encode(), "application/json")
    answer = tagged_server.rest.post(f"/v1/models/{MODEL}/generate", **request)
    assert answer.status_code == 400
    body = answer.json()
    assert body["field"] == "words" and "'dance'" in body["detail"]
    assert all(name in body["detail"] for name in (*GESTURE_CLASSES, "none"))


def test_a_version_without_gesture_tags_refuses_a_tagged_request(tagged_server, speech):
    request = multipart(speech, words=False)
    request["files"]["words"] = ("words.json", json.dumps(tagged_words(speech, w0="wave")).encode(), "application/json")
    answer = tagged_server.rest.post(f"/v1/models/{PLAIN}/generate", **request)
    assert answer.status_code == 400
    assert answer.json()["field"] == "words" and "has no gesture tags" in answer.json()["detail"]
    untagged = tagged_server.rest.post(f"/v1/models/{PLAIN}/generate", **multipart(speech))
    assert untagged.status_code == 200 and "gesture" not in json.dumps(untagged.json()["words"])


def test_inline_transcript_tags(tagged_server, speech):
    transcript = "[wave] Hello there. Goodbye my [guide]friend, see you tomorrow"
    answer = tagged_server.rest.post(f"/v1/models/{MODEL}/generate", **multipart(speech, words=False,
                                                                                    transcript=transcript))
    assert answer.status_code == 200, answer.text
    words = answer.json()["words"]
    assert [w["word"] for w in words] == ["Hello", "there.", "Goodbye", "my", "friend,", "see", "you", "tomorrow"]
    assert {w["word"]: w["gesture"] for w in words if "gesture" in w} == {"Hello": "wave", "friend,": "guide"}
    refused = tagged_server.rest.post(f"/v1/models/{MODEL}/generate", **multipart(
        speech, words=False, transcript="[jump] Hello there. Goodbye my friend, see you tomorrow"))
    assert refused.status_code == 400 and refused.json()["field"] == "transcript" and "'jump'" in refused.json()["detail"]


def test_grpc_words_carry_tags(tagged_server, speech):
    from service.grpc_server import pb
    words = [pb.Word(**w) for w in tagged_words(speech, w1="call")]
    response = tagged_server.stub().Generate(pb.GenerateRequest(model=MODEL, audio=speech.wav, words=words, seed=1))
    assert [w.gesture for w in response.words] == ["", "call"] + [""] * (len(words) - 2)
    with pytest.raises(grpc.RpcError) as error:
        tagged_server.stub().Generate(pb.GenerateRequest(model=PLAIN, audio=speech.wav, words=words))
    assert error.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "has no gesture tags" in error.value.details()


def _pcm(speech) -> bytes:
    audio, _ = sf.read(io.BytesIO(speech.wav), dtype="int16")
    return audio.tobytes()


def test_grpc_live_word_events_carry_tags(tagged_server, speech):
    from service.grpc_server import pb
    words = tagged_words(speech, w0="respond")
    requests = [pb.LiveRequest(start=pb.LiveStart(model=MODEL, encoding=pb.AUDIO_ENCODING_PCM_S16LE,
                                                  sample_rate=speech.rate, seed=2)),
                *[pb.LiveRequest(word=pb.Word(**w)) for w in words],
                pb.LiveRequest(audio=_pcm(speech)), pb.LiveRequest(end=pb.LiveEnd())]
    _, _, status = collect(tagged_server.stub(), iter(requests))
    assert [w.gesture for w in status.words] == ["respond"] + [""] * (len(words) - 1)
    bad = [requests[0], pb.LiveRequest(word=pb.Word(**{**words[0], "gesture": "dance"})), requests[-1]]
    with pytest.raises(grpc.RpcError) as error:
        collect(tagged_server.stub(), iter(bad))
    assert error.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "'dance'" in error.value.details()


def test_websocket_word_events_carry_tags(tagged_server, speech):
    words = tagged_words(speech, w2="byebye")
    start = json.dumps({"type": "start", "encoding": "pcm_s16le", "sample_rate": speech.rate, "seed": 2})
    messages = [start, *[json.dumps({"type": "word", **w}) for w in words], _pcm(speech), json.dumps({"type": "end"})]
    answer, code = asyncio.run(last_answer(tagged_server, *messages, model=MODEL))
    assert answer["type"] == "end" and code == 1000
    assert [w.get("gesture") for w in answer["words"]] == [None, None, "byebye"] + [None] * (len(words) - 3)
    refused, code = asyncio.run(last_answer(tagged_server, start, json.dumps({"type": "word", **words[2]}),
                                            model=PLAIN))
    assert refused["type"] == "error" and refused["field"] == "word" and "has no gesture tags" in refused["detail"]
    assert code == 4400
