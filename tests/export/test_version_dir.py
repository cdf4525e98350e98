import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from bodyformer.runtime.manifest import REQUIRED_FILES, ModelManifest
from bodyformer.runtime.store import project_store, scan_store
from modelkit import export_random_model


def test_version_directory_is_complete(tmp_path):
    directory = tmp_path / "store" / "random" / "4"
    manifest = export_random_model(directory)
    assert manifest.version == 4 and manifest.name == "random"
    for name in REQUIRED_FILES + ("model.json", "encoder.onnx", "decoder_step.onnx"):
        assert (directory / name).is_file(), name
    values = json.loads((directory / "model.json").read_text())
    for key in ("name", "version", "fps", "audio_rate", "feature_layout", "joint_names", "window_frames",
                "seed_frames", "latent_dim", "text_encoder", "pause_seconds", "training_data", "licence",
                "evaluation", "graphs", "created", "parents"):
        assert key in values, key
    step = values["graphs"]["decoder_step"]
    inputs = {spec["name"]: spec for spec in step["inputs"]}
    assert inputs["prev_pose"]["shape"] == ["samples", 6 * manifest.num_joints]
    assert inputs["step"]["dtype"] == "int64"
    assert inputs["self_k.0"]["shape"][-1] == "cache"  # a dynamic axis: the runtime grows the cache
    assert [o["name"] for o in values["graphs"]["encoder"]["outputs"]][:2] == ["cross_k.0", "cross_v.0"]
    assert "## Licence" in (directory / "MODEL_CARD.md").read_text()
    with np.load(directory / "prior.npz", allow_pickle=False) as prior:
        assert prior["mu"].shape == (manifest.latent_dim,)
    assert ModelManifest.load(directory) == manifest


def test_exported_directory_loads_and_generates_without_torch(tmp_path):
    directory = tmp_path / "store" / "random" / "1"
    export_random_model(directory)
    script = f"""
import importlib
try:
    importlib.import_module("torch")
    raise SystemExit("torch is importable: the blocker did not load")
except ModuleNotFoundError:
    pass
import numpy as np
from bodyformer.runtime.model import GestureModel
from bodyformer.runtime.output import to_bvh
from bodyformer.speech.features import SpeechFeatures
model = GestureModel({str(directory)!r})
model.load()
T = 45
features = SpeechFeatures(np.zeros((T, 59), np.float32), np.zeros(T, np.int8), np.arange(T, dtype=np.float32), 20, False, ())
rotations = model.generate(features, 2, seed=1).rotations
to_bvh(model.skeleton, rotations[0], 20)
print(rotations.shape)
"""
    no_torch = Path(__file__).resolve().parents[1] / "fixtures" / "notorch"  # its sitecustomize.py blocks torch
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                            env={**os.environ, "PYTHONPATH": str(no_torch)})
    assert result.returncode == 0, result.stderr
    assert "(2, 45," in result.stdout


def test_the_manifests_network_is_the_config_less_what_the_manifest_states_elsewhere():
    from dataclasses import fields

    from bodyformer.nn.config import BodyFormerConfig
    from bodyformer.runtime.manifest import STATED_ELSEWHERE, Network

    network, config = {f.name for f in fields(Network)}, {f.name for f in fields(BodyFormerConfig)}
    assert network | set(STATED_ELSEWHERE) == config and not network & set(STATED_ELSEWHERE)


def test_shipped_model_cards_state_their_licence_once():
    # the cards of model_store/ are edited by hand after export (figures, recipes): one Licence section
    # each, naming the licence the model's manifest carries
    versions = [d for found in scan_store(project_store()).values() for d in found.values()]
    assert versions, project_store()
    for card in (d / "MODEL_CARD.md" for d in versions):
        text = card.read_text()
        assert text.count("\n## Licence\n") == 1, card
        licence = ModelManifest.load(card.parent).licence
        assert licence and licence in text.split("\n## Licence\n", 1)[1].split("\n## ", 1)[0], card
