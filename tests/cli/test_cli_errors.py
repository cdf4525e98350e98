"""Mistakes give one line and exit status 2; --debug and BODYFORMER_DEBUG=1 show the traceback."""
from __future__ import annotations

import pytest

from bodyformer.nn.config import MODEL_CONFIGS
from clikit import one_line_error


@pytest.mark.parametrize("args", [
    ("generate", "--no-such-flag"),
    ("generate", "speech.wav"),  # -o is required
    ("corpus", "build", "--out", "c"),  # --source is required: no default outside the checkout
    ("train", "--corpus", "c", "--out", "o", "--config", "huge"),
    ("nonsense",),
])
def test_a_wrong_argument_is_one_line(bodyformer, args):
    line = one_line_error(bodyformer(*args))
    assert line.startswith("bodyformer") and "--help" in line


def test_a_missing_file_is_one_line(bodyformer):
    line = one_line_error(bodyformer("features", "missing.wav", "-o", "f.npz"))
    assert line.startswith("bodyformer features: ") and "missing.wav" in line


def test_export_without_its_inputs_is_one_line(bodyformer):
    line = one_line_error(bodyformer("export", "--checkpoint", "missing.pt", "--out", "store/m/1"))
    assert line.startswith("bodyformer export: ") and "missing.pt" in line


@pytest.mark.parametrize("how", ["flag", "environment"])
def test_debug_shows_the_traceback(bodyformer, how):
    args = ("--debug",) if how == "flag" else ()
    result = bodyformer(*args, "features", "missing.wav", "-o", "f.npz",
                        env={"BODYFORMER_DEBUG": "1"} if how == "environment" else None)
    assert result.returncode != 0 and "Traceback" in result.stderr and "FileNotFoundError" in result.stderr


def test_train_offers_the_config_tables_names_without_loading_torch(bodyformer):
    result = bodyformer("train", "--help", timeout=30)
    assert result.returncode == 0
    for name in MODEL_CONFIGS:
        assert name in result.stdout
