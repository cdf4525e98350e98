"""bench/real_speech.py: its set of real recordings, and the bench end to end on one committed clip
with a random-weights model."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import soundfile

from bodyformer.speech.audio import decode_audio

ROOT = Path(__file__).resolve().parents[2]
BENCH = ROOT / "bench" / "real_speech.py"
MANIFEST = ROOT / "bench" / "real_speech_clips" / "clips.json"
FIXTURES = ROOT / "tests" / "fixtures"
SHORT_CLIP = "pocketsphinx-cards-005"  # 3.5 s, with a transcript


def test_the_set_is_real_varied_attributed_and_mostly_committed():
    clips = json.loads(MANIFEST.read_text())["clips"]
    assert len(clips) >= 8 and len({c["id"] for c in clips}) == len(clips)
    assert {c["part"] for c in clips} == {"development", "held-out"}
    assert sum(c["part"] == "held-out" for c in clips) >= 4
    assert all(c["licence"] and c["source"] for c in clips)
    committed = [c for c in clips if "file" in c]
    assert sum(c["transcript"] is not None for c in clips) >= 3
    kinds = set()
    for clip in committed:
        info = soundfile.info(MANIFEST.parent / clip["file"])
        kinds |= {info.format, f"{info.samplerate} Hz", f"{info.channels} channels"}
        assert 2.0 < info.duration <= 30.0
        assert decode_audio((MANIFEST.parent / clip["file"]).read_bytes(), 16_000).size > 0
    assert {"FLAC", "MP3", "2 channels", "44100 Hz", "8000 Hz"} <= kinds
    assert sum((MANIFEST.parent / c["file"]).stat().st_size for c in committed) < 3_000_000


@pytest.fixture(scope="module")
def capture_corpus(tmp_path_factory) -> Path:
    """A one-recording corpus in the demo layout: a real capture (Bandai Namco) with real speech."""
    test = tmp_path_factory.mktemp("corpus") / "test"
    test.mkdir()
    shutil.copy(FIXTURES / "bvh" / "dataset-1_byebye_angry_001.bvh", test / "capture.bvh")
    shutil.copy(FIXTURES / "speech" / "speech_16k.wav", test / "capture.wav")
    shutil.copy(FIXTURES / "speech" / "words.tsv", test / "capture.tsv")
    return test.parent


def run_bench(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(BENCH), *args], capture_output=True, text=True, timeout=600)


def test_the_bench_scores_a_short_clip_with_and_without_words(capture_corpus, tmp_path):
    from modelkit import export_random_model

    model = tmp_path / "store" / "random" / "1"
    export_random_model(model)
    out = tmp_path / "report"
    result = run_bench("--models", str(model), "--clips", SHORT_CLIP, "--samples", "2", "--corpus", str(capture_corpus),
                       "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert "the development part" in result.stdout and "held-out part is scored only with --held-out" in result.stdout
    assert f"| {SHORT_CLIP} | 3.5 | {model} |" in result.stdout
    results = json.loads((out / "results.json").read_text())
    assert results["part"] == "development" and results["capture"]["hands"] > 0
    (row,) = results["rows"]
    assert row["hands"] > 0 and row["words"] > 0 and row["words"] != row["hands"]  # the transcript was aligned
    assert all(row[v] > 0 for v in ("-20 dB", "+10 dB", "noise -40 dBFS"))
    assert 0 <= row["bc"] <= 1 and row["bc_control"] is None  # one clip: no other clip's audio
    assert (out / "REPORT.md").read_text().startswith("# Real speech: 1 clip, the development part")
    assert (out / "real_speech.png").stat().st_size > 0


def test_held_out_clips_are_scored_only_when_asked():
    result = run_bench("--clips", "jfk-inaugural")
    assert result.returncode != 0 and "not in the development part (add --held-out)" in result.stderr
