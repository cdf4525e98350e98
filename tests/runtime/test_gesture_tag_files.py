"""A version's gesture tags file: named by its manifest with its classes, checked when the model loads."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bodyformer.constants import WORD_DIM
from bodyformer.export.version_dir import add_gesture_tags
from bodyformer.runtime.manifest import ModelFileError, ModelManifest
from bodyformer.runtime.model import GestureModel
from bodyformer.speech.gesture_tags import GESTURE_TAGS_FILE, GestureTags
from modelkit import export_random_model

ENCODERS = Path(__file__).resolve().parents[2] / "model_store" / "text-encoders"
TAGS = GestureTags(("bow", "wave"), np.ones((2, WORD_DIM), np.float32), np.zeros(WORD_DIM, np.float32))


@pytest.fixture()
def version(tmp_path):
    (tmp_path / "store").mkdir()
    (tmp_path / "store" / "text-encoders").symlink_to(ENCODERS)
    directory = tmp_path / "store" / "demo" / "1"
    export_random_model(directory, name="demo")
    return directory


def test_the_manifest_names_the_file_and_its_classes(version):
    assert ModelManifest.load(version).gestures == ()
    manifest = add_gesture_tags(version, TAGS)
    assert (manifest.gesture_tags, manifest.gestures) == (GESTURE_TAGS_FILE, ("bow", "wave"))
    model = GestureModel(version)
    model.load()
    assert model.featurizer.gesture_tags.classes == ("bow", "wave")


def test_a_missing_or_disagreeing_file_is_a_model_file_error(version):
    add_gesture_tags(version, TAGS)
    values = json.loads((version / "model.json").read_text())
    (version / "model.json").write_text(json.dumps({**values, "gestures": ["bow", "call"]}))
    with pytest.raises(ModelFileError, match=r"its classes \['bow', 'wave'\] are not the manifest's gestures"):
        GestureModel(version).load()
    (version / GESTURE_TAGS_FILE).unlink()
    with pytest.raises(ModelFileError, match="gesture_tags.npz: missing"):
        ModelManifest.load(version)
