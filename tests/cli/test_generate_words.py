"""generate (and features) --words in an engine's format, and --transcript, as a user runs them."""
from __future__ import annotations

import json

import pytest

from bodyformer.motion import read_bvh
from clikit import ROOT, one_line_error

SPEECH = ROOT / "tests" / "fixtures" / "speech"


@pytest.mark.parametrize("name", sorted(path.name for path in (SPEECH / "words").glob("*.js*")))
def test_each_engine_file(bodyformer, name):
    result = bodyformer("generate", str(SPEECH / "speech_16k.wav"), "--words", str(SPEECH / "words" / name),
                        "-o", "engine.bvh")
    assert (result.returncode, result.stderr) == (0, "")
    assert read_bvh(bodyformer.cwd / "engine.bvh").fps == 20


@pytest.mark.parametrize("command, out", [("generate", "zero.bvh"), ("features", "zero.npz")])
def test_repairs_go_to_stderr(bodyformer, tmp_path, command, out):
    """generate and features read word timings as the service does: repaired, each repair a line."""
    zero = tmp_path / "whisper.json"
    zero.write_text(json.dumps([{"word": " I", "start": 0.4, "end": 0.4}, {"word": " see", "start": 0.4, "end": 0.9}]))
    result = bodyformer(command, str(SPEECH / "speech_16k.wav"), "--words", str(zero), "-o", out)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ("word timings: gave 1 word of zero length time shared with their neighbours: "
                             "word 0 ('I')\n")


def test_a_transcript_is_aligned(bodyformer):
    result = bodyformer("generate", str(SPEECH / "speech_16k.wav"), "--transcript",
                        "hello there goodbye my friend see you tomorrow", "--format", "json", "-o", "aligned.json")
    assert result.returncode == 0, result.stderr
    answer = json.loads((bodyformer.cwd / "aligned.json").read_text())
    assert answer["words_format"] == "transcript" and answer["samples"][0]["frames"]


def test_words_that_cannot_be_right_are_one_line(bodyformer, tmp_path):
    late = tmp_path / "late.json"
    late.write_text(json.dumps([{"word": "hello", "start": 0.4, "end": 9.8}]))
    line = one_line_error(bodyformer("generate", str(SPEECH / "speech_16k.wav"), "--words", str(late), "-o", "x"))
    assert line == ("bodyformer generate: word timings (words[0]): word 0 ('hello') ends at 9.80 s, after the audio "
                    "ends at 5.91 s")  # the service's message

