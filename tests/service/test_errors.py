"""One error table for both transports: every error type is in it, and live, REST and gRPC
answer each client mistake with the status and code the table gives it."""
from __future__ import annotations

import grpc
import pytest

from service import errors
from service.errors import STATUS
from servicekit import grpc_request, multipart

BY_CODE = {cls.code: cls for cls in STATUS}


def test_every_error_type_is_in_the_table():
    subclasses = set(errors.ServiceError.__subclasses__())
    assert subclasses == set(STATUS)
    assert len(BY_CODE) == len(STATUS), "each error has its own `error` value"
    for cls, (http, _) in STATUS.items():
        assert (http >= 500) == (cls in (errors.InternalError, errors.ModelNotReady, errors.ShuttingDown,
                                         errors.DeadlineExceeded)), cls


CASES = {
    # name: (REST path model, multipart fields, gRPC request fields, words?, expected error, field)
    "unknown model": ("nosuch", {}, {"model": "nosuch"}, True, "model_not_found", "model"),
    "dotdot name": ("%2E%2E", {}, {"model": ".."}, True, "invalid_input", "model"),
    "dotfile name": (".hidden", {}, {"model": ".hidden"}, True, "invalid_input", "model"),
    "dotdot in name": ("a..b", {}, {"model": "a..b"}, True, "invalid_input", "model"),
    "unknown version": ("demo@7", {}, {"model": "demo@7"}, True, "model_not_found", "model"),
    "too many samples": ("default", {"num_samples": 99}, {"num_samples": 99}, True, "invalid_input", "num_samples"),
    "bad temperature": ("default", {"temperature": 50}, {"temperature": 50}, True, "invalid_input", "temperature"),
    "seed too large": ("default", {"seed": 2**40}, {"seed": 2**40}, True, "invalid_input", "seed"),
}


def _rest(server, speech, path_model, fields, words):
    return server.rest.post(f"/v1/models/{path_model}/generate", **multipart(speech, words, **fields))


def _grpc(server, speech, fields, words):
    with pytest.raises(grpc.RpcError) as caught:
        server.stub().Generate(grpc_request(speech, words, **fields))
    return caught.value


def _check(response, rpc_error, expected: str, field: str | None):
    body = response.json()
    assert body["error"] == expected, body
    assert body.get("field") == field, body
    http, code = STATUS[BY_CODE[expected]]
    assert response.status_code == http
    assert rpc_error.code() == code, rpc_error.details()
    trailing = dict(rpc_error.trailing_metadata())
    assert trailing["bodyformer-error"] == expected
    assert trailing.get("bodyformer-field") == field


@pytest.mark.parametrize("case", CASES)
def test_transports_agree(server, speech, case):
    path_model, rest_fields, grpc_fields, words, expected, field = CASES[case]
    _check(_rest(server, speech, path_model, rest_fields, words),
           _grpc(server, speech, grpc_fields, words), expected, field)


def test_undecodable_audio(server, speech):
    from service.grpc_server import pb
    response = server.rest.post("/v1/models/default/generate", files={"audio": ("a.wav", b"RIFF not audio")})
    with pytest.raises(grpc.RpcError) as caught:
        server.stub().Generate(pb.GenerateRequest(audio=b"RIFF not audio"))
    _check(response, caught.value, "invalid_input", "audio")
    truncated = speech.wav[: len(speech.wav) // 2]
    response = server.rest.post("/v1/models/default/generate", files={"audio": ("a.wav", truncated)})
    assert response.status_code == 400 and "truncated" in response.json()["detail"]


def test_bad_word_timings(server, speech):
    from service.grpc_server import pb
    late = [{"word": "hello", "start": 0.1, "end": speech.seconds + 5}]
    import json
    response = server.rest.post("/v1/models/default/generate",
                                files={"audio": ("a.wav", speech.wav)}, data={"words": json.dumps(late)})
    with pytest.raises(grpc.RpcError) as caught:
        server.stub().Generate(pb.GenerateRequest(audio=speech.wav, words=[pb.Word(**late[0])]))
    _check(response, caught.value, "invalid_input", "words")
    assert "words[0]" in response.json()["detail"]
    unreadable = server.rest.post("/v1/models/default/generate",
                                  files={"audio": ("a.wav", speech.wav), "words": ("w.json", b"[{\"nope\": 1}]")})
    assert unreadable.status_code == 400 and unreadable.json()["field"] == "words"


@pytest.mark.parametrize("request_kwargs, field", [
    ({"data": {"num_samples": "two"}}, "num_samples"),
    ({"data": {"format": "fbx"}}, "format"),
    ({"data": {"colour": "red"}}, "colour"),
])
def test_bad_form_parameters(server, speech, request_kwargs, field):
    response = server.rest.post("/v1/models/default/generate", files={"audio": ("a.wav", speech.wav)}, **request_kwargs)
    assert response.status_code == 400
    assert response.json()["error"] == "invalid_input" and response.json()["field"] == field


@pytest.mark.parametrize("body, field", [
    (b"{not json", "body"),
    (b'{"audio_base64": "***"}', "audio_base64"),
    (b'{"words": []}', "audio_base64"),
    (b'{"audio_base64": "AAAA", "num_samples": -1}', "num_samples"),
])
def test_bad_json_bodies(server, body, field):
    response = server.rest.post("/v1/models/default/generate", content=body,
                                headers={"content-type": "application/json"})
    assert response.status_code == 400, response.text
    assert response.json()["field"] == field


def test_no_body_and_wrong_content_type(server):
    assert server.rest.post("/v1/models/default/generate").status_code == 400
    response = server.rest.post("/v1/models/default/generate", content=b"abc", headers={"content-type": "text/plain"})
    assert response.status_code == 400 and response.json()["field"] == "content-type"
    missing_audio = server.rest.post("/v1/models/default/generate", data={"seed": "1"},
                                     files={"words": ("w.json", b"[]")})
    assert missing_audio.status_code == 400 and missing_audio.json()["field"] == "audio"


def test_unknown_routes_and_methods_keep_the_body_shape(server):
    for response in (server.rest.get("/v1/nothing"), server.rest.delete("/v1/models")):
        assert response.status_code in (404, 405)
        assert set(response.json()) == {"error", "detail"}
