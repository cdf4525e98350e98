"""Give a version directory exported before the step engine its decoder_batch.onnx, from its checkpoint:
`python -m bodyformer.export.add_batch_graph CHECKPOINT VERSION_DIR`.

The new graph is written beside the others and named in the manifest only once a generation through
it (runtime.step_engine) agrees with the version's own decoder_step.onnx within TOLERANCE on every
rotation, so a wrong checkpoint cannot slip in; nothing else in the directory changes.
"""
from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from pathlib import Path

import numpy as np

from bodyformer.export.onnx_export import DECODER_BATCH_FILE, export_batch_graph
from bodyformer.runtime.manifest import MANIFEST_FILE, GraphSpec
from bodyformer.runtime.model import GestureModel
from bodyformer.speech.features import SpeechFeatures
from bodyformer.train.checkpoint import load_model

TOLERANCE = 1e-5


def add_batch_graph(checkpoint: Path, directory: Path) -> float:
    """Export, check, and name the graph in the manifest; returns the largest rotation difference."""
    model, _ = load_model(checkpoint)
    spec = export_batch_graph(model, directory)
    difference = _largest_difference(directory, spec)
    if difference > TOLERANCE:
        (directory / spec.file).unlink()
        raise ValueError(f"{checkpoint} does not make {directory}'s motion: rotations differ by {difference:.2e}")
    path = directory / MANIFEST_FILE
    manifest = json.loads(path.read_text())
    manifest["graphs"]["decoder_batch"] = asdict(spec)
    path.write_text(json.dumps(manifest, indent=2) + "\n")
    return difference


def _largest_difference(directory: Path, spec: GraphSpec) -> float:
    """Generate through both graphs: 3 samples over more than two windows of random speech features."""
    alone = GestureModel(directory, step_engine=False)
    alone.load()
    batched = GestureModel(directory)
    batched.manifest.graphs["decoder_batch"] = spec  # as the manifest will name it
    batched.load()
    m = alone.manifest
    frames = 2 * m.window_frames + m.window_frames // 2
    rng = np.random.default_rng(0)
    features = SpeechFeatures(rng.standard_normal((frames, m.speech_dim)).astype(np.float32),
                              (np.arange(frames) // 40 % 3).astype(np.int8),
                              (np.arange(frames) % 40).astype(np.float32), m.fps, False, ())
    a = alone.generate(features, 3, seed=0).rotations
    b = batched.generate(features, 3, seed=0).rotations
    return float(np.abs(a - b).max())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("checkpoint", type=Path)
    parser.add_argument("directory", type=Path)
    args = parser.parse_args()
    difference = add_batch_graph(args.checkpoint, args.directory)
    print(f"{args.directory / DECODER_BATCH_FILE}: rotations within {difference:.2e} of decoder_step.onnx's")


if __name__ == "__main__":
    main()
