"""`bodyformer features`: the .npz it writes and the errors it gives."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bodyformer.cli import main
from bodyformer.constants import SPEECH_DIM
from bodyformer.runtime.store import resolve_model

ROOT = Path(__file__).resolve().parents[2]


def test_without_words_needs_no_pca(tmp_path, speech_dir, capsys):
    out = tmp_path / "features.npz"
    assert main(["features", str(speech_dir / "speech_22k.wav"), "-o", str(out)]) == 0
    with np.load(out, allow_pickle=False) as saved:
        assert saved["features"].shape == (119, SPEECH_DIM) and saved["features"].dtype == np.float32
        assert saved["mode"].shape == saved["mode_time"].shape == (119,) and saved["mode"].dtype == np.int8
        assert int(saved["fps"]) == 20 and not bool(saved["has_words"])
    assert "119 frames" in capsys.readouterr().out


def test_words_without_a_pca_or_a_default_model_say_how_to_get_one(tmp_path, speech_dir, capsys):
    code = main(["features", str(speech_dir / "speech_16k.wav"), "--words", str(speech_dir / "words.tsv"),
                 "--store", str(tmp_path / "empty-store"), "-o", str(tmp_path / "f.npz")])
    assert code == 2 and "pass --model" in capsys.readouterr().err


@pytest.mark.parametrize("audio, words, message", [
    ("words.tsv", None, "audio could not be decoded"),
    ("speech_16k.wav", "speech_16k.wav", "not UTF-8"),
    ("missing.wav", None, "No such file"),
])
def test_bad_inputs_are_reported(tmp_path, speech_dir, capsys, audio, words, message):
    argv = ["features", str(speech_dir / audio), "-o", str(tmp_path / "f.npz")]
    argv += ["--words", str(speech_dir / words)] if words else []
    assert main(argv) == 2 and message in capsys.readouterr().err


def test_with_words_and_a_pca(tmp_path, speech_dir, speech_words, encoder_dir):
    from bodyformer.speech.pca import WordPCA

    # any 384 -> 32 basis will do to check the plumbing
    rng = np.random.default_rng(0)
    WordPCA.fit(rng.standard_normal((64, 384)), dim=32).save(tmp_path / "word_pca.npz")
    out = tmp_path / "features.npz"
    code = main(["features", str(speech_dir / "speech_16k.flac"), "--words", str(speech_dir / "words_long.TextGrid"),
                 "--pca", str(tmp_path / "word_pca.npz"), "--text-encoder", str(encoder_dir), "-o", str(out)])
    assert code == 0
    with np.load(out, allow_pickle=False) as saved:
        assert bool(saved["has_words"]) and np.abs(saved["features"][:, 27:]).sum() > 0


def test_with_a_model_version_directory(tmp_path, speech_dir, encoder_dir, capsys):
    from bodyformer.runtime.manifest import REQUIRED_FILES
    from bodyformer.speech.pca import WordPCA

    store = tmp_path / "model_store"
    (store / "text-encoders").mkdir(parents=True)
    (store / "text-encoders" / "minilm").symlink_to(encoder_dir)
    version = store / "demo" / "1"
    version.mkdir(parents=True)
    for name in REQUIRED_FILES + ("encoder.onnx", "decoder_step.onnx", "decoder_batch.onnx"):
        (version / name).write_bytes(b"")  # the features command reads only the PCA
    WordPCA.fit(np.random.default_rng(0).standard_normal((64, 384)), dim=32).save(version / "word_pca.npz")
    # a real model's manifest, on the test's text encoder
    manifest = json.loads((resolve_model("demo", ROOT / "model_store") / "model.json").read_text())
    (version / "model.json").write_text(json.dumps({**manifest, "version": 1, "text_encoder": "text-encoders/minilm"}))
    code = main(["features", str(speech_dir / "speech_22k_stereo.ogg"),
                 "--words", str(speech_dir / "words_google.json"), "--model-dir", str(version), "-o", str(tmp_path / "f.npz")])
    assert code == 0, capsys.readouterr().err
    assert "8 words" in capsys.readouterr().out


def test_the_command_module_imports_nothing_heavy():
    script = ("import sys, bodyformer.cli.features_command; "
              "print(sorted({'numpy', 'librosa', 'onnxruntime', 'soundfile'} & set(sys.modules)))")
    assert subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True).stdout == "[]\n"
