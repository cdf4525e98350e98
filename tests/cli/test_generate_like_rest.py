"""`bodyformer generate` runs the service's request core: for the same request and seed it writes
REST's answer byte for byte (the JSON document; the files of its zip, under the zip's names), and
refuses an -o that cannot hold the answer. REST is the real app on the repository's own store."""
from __future__ import annotations

import io
import sys
import zipfile

import pytest

from clikit import EXAMPLES, ROOT, one_line_error

sys.path.insert(0, str(ROOT / "tests" / "service"))
from servicekit import LiveServer, settings_for  # noqa: E402

SPEECH, WORDS = EXAMPLES / "speech.wav", EXAMPLES / "speech_words.json"


@pytest.fixture(scope="module")
def rest():
    server = LiveServer(settings_for(ROOT / "model_store"))
    server.wait_ready(timeout=240)
    yield server.rest
    server.stop()


def _rest_answer(rest, answer_format: str, num_samples: int):
    response = rest.post("/v1/models/default/generate", data={"seed": "7", "num_samples": str(num_samples),
                                                              "format": answer_format},
                         files={"audio": ("speech.wav", SPEECH.read_bytes()), "words": ("w.json", WORDS.read_bytes())})
    assert response.status_code == 200, response.text
    return response


def test_json_is_rest_s_answer(bodyformer, rest):
    result = bodyformer("generate", str(SPEECH), "--words", str(WORDS), "--seed", "7", "-n", "2", "--format", "json",
                        "-o", "answer.json")
    assert result.returncode == 0, result.stderr
    assert (bodyformer.cwd / "answer.json").read_bytes() == _rest_answer(rest, "json", 2).content


def test_several_bvh_are_the_files_of_rest_s_zip(bodyformer, rest):
    result = bodyformer("generate", str(SPEECH), "--words", str(WORDS), "--seed", "7", "-n", "2", "-o", "takes")
    assert result.returncode == 0, result.stderr
    archive = zipfile.ZipFile(io.BytesIO(_rest_answer(rest, "bvh", 2).content))
    assert sorted(p.name for p in (bodyformer.cwd / "takes").iterdir()) == sorted(archive.namelist())
    for name in archive.namelist():
        assert (bodyformer.cwd / "takes" / name).read_bytes() == archive.read(name), name
    one = bodyformer("generate", str(SPEECH), "--words", str(WORDS), "--seed", "7", "-o", "one.bvh")
    assert one.returncode == 0, one.stderr
    assert (bodyformer.cwd / "one.bvh").read_bytes() == _rest_answer(rest, "bvh", 1).content


@pytest.mark.parametrize("args, expected", [
    (("-n", "2", "-o", "two.bvh"), "2 samples are 2 BVH files: give -o a folder"),
    (("--format", "json", "-o", "answer.bvh"), "-o answer.bvh names a .bvh file, but --format is json"),
])
def test_an_out_that_cannot_hold_the_answer_is_one_line(bodyformer, args, expected):
    line = one_line_error(bodyformer("generate", str(SPEECH), *args))
    assert line == f"bodyformer generate: {expected}"
