import bvhio
import numpy as np

from bodyformer.motion.bvh import read_bvh
from bodyformer.runtime.output import to_bvh, to_json_frames


def test_bvh_reads_back_with_our_reader_and_bvhio(model, tmp_path, features):
    rotations = model.generate(features(25), 1, seed=0).rotations[0]
    text = to_bvh(model.skeleton, rotations, model.manifest.fps)
    ours = read_bvh(text)
    assert ours.num_frames == 25 and ours.skeleton.names == model.manifest.joint_names
    assert ours.fps == 20
    np.testing.assert_allclose(ours.rotations(), rotations, atol=1e-4)
    path = tmp_path / "out.bvh"
    path.write_text(text)
    theirs = bvhio.readAsBvh(str(path))
    assert theirs.FrameCount == 25
    assert len(theirs.Root.layout()) == model.manifest.num_joints


def test_json_frames_are_unit_quaternions(model, features):
    rotations = model.generate(features(10), 1, seed=0).rotations[0]
    frames = np.asarray(to_json_frames(rotations))
    assert frames.shape == (10, model.manifest.num_joints, 4)
    np.testing.assert_allclose(np.linalg.norm(frames, axis=-1), 1.0, atol=1e-5)
