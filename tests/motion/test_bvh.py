from pathlib import Path

import numpy as np
import pytest

from bodyformer.motion import BVH, BVHError, read_bvh, write_bvh

FIXTURES = Path(__file__).parents[1] / "fixtures" / "bvh"
SHARED_CLIPS = Path(__file__).parents[3] / "shared" / "data" / "bandai-namco"

FIXTURE_CLIPS = sorted(FIXTURES.glob("*.bvh"))


def assert_round_trip(bvh: BVH) -> None:
    again = read_bvh(write_bvh(bvh))
    a, b = bvh.skeleton, again.skeleton
    assert a.names == b.names and a.channels == b.channels
    np.testing.assert_array_equal(a.parents, b.parents)
    np.testing.assert_allclose(a.offsets, b.offsets, atol=1e-4)
    assert a.end_sites.keys() == b.end_sites.keys()
    for j in a.end_sites:
        np.testing.assert_allclose(a.end_sites[j], b.end_sites[j], atol=1e-4)
    assert again.frame_time == pytest.approx(bvh.frame_time)
    np.testing.assert_allclose(again.values, bvh.values, atol=1e-4)


@pytest.mark.parametrize("path", FIXTURE_CLIPS, ids=lambda p: p.name)
def test_round_trip_fixtures(path):
    assert_round_trip(read_bvh(path))


@pytest.mark.slow
@pytest.mark.skipif(not SHARED_CLIPS.is_dir(), reason="shared Bandai Namco clips not present")
def test_round_trip_every_shared_clip():
    clips = sorted(SHARED_CLIPS.glob("*.bvh"))
    assert clips
    for path in clips:
        assert_round_trip(read_bvh(path))


def test_bandai_layout():
    bvh = read_bvh(FIXTURES / "dataset-1_byebye_angry_001.bvh")
    assert bvh.skeleton.num_joints == 22
    assert all(c == ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")
               for c in bvh.skeleton.channels)
    assert bvh.fps == 30.0
    assert bvh.values.shape == (bvh.num_frames, 132)


def test_genea_layout(genea_text):
    bvh = read_bvh(genea_text)
    assert bvh.skeleton.names == ("Hips", "Spine", "Head", "RightArm", "RightUpLeg")
    np.testing.assert_array_equal(bvh.skeleton.parents, [-1, 0, 1, 1, 0])
    assert bvh.skeleton.channels[1] == ("Zrotation", "Xrotation", "Yrotation")
    assert sorted(bvh.skeleton.end_sites) == [2, 3, 4]
    assert bvh.fps == 20.0
    np.testing.assert_allclose(bvh.root_positions()[1], [1.75, 92.5, -3.0])
    # Spine on frame 1 is Z=2.5, X=-1, Y=0.5 degrees: R = Rz @ Rx @ Ry
    z, x, y = np.radians([2.5, -1, 0.5])
    rz = np.array([[np.cos(z), -np.sin(z), 0], [np.sin(z), np.cos(z), 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, np.cos(x), -np.sin(x)], [0, np.sin(x), np.cos(x)]])
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    np.testing.assert_allclose(bvh.rotations()[1, 1], rz @ rx @ ry, atol=1e-12)
    # joints without position channels keep their offsets
    np.testing.assert_allclose(bvh.translations()[2, 2], [0, 20, 1.5])


ODD_LAYOUT = """HIERARCHY
ROOT pelvis {
  OFFSET 1 2 3
  CHANNELS 6 Yrotation Xrotation Zrotation Xposition Zposition Yposition
  JOINT knee {
    OFFSET 0 -40 0
    CHANNELS 1 Xrotation
    End Site {
      OFFSET 0 -40 0
    }
  }
  JOINT tail {
    OFFSET 0 0 -5
    CHANNELS 0
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
10 20 30 1 2 3 45
-10 -20 -30 4 5 6 -45
"""


def test_other_layout_round_trips():
    bvh = read_bvh(ODD_LAYOUT)
    assert bvh.skeleton.channels[0][:3] == ("Yrotation", "Xrotation", "Zrotation")
    assert bvh.skeleton.channels[2] == ()
    np.testing.assert_allclose(bvh.root_positions(), [[1, 3, 2], [4, 6, 5]])
    np.testing.assert_allclose(np.degrees(np.arctan2(bvh.rotations()[0, 1, 2, 1],
                                                     bvh.rotations()[0, 1, 1, 1])), 45)
    assert_round_trip(bvh)


def test_from_rotations_reproduces_rotations():
    bvh = read_bvh(FIXTURES / "dataset-2_raise-up-left-hand_active_009.bvh")
    rebuilt = BVH.from_rotations(bvh.skeleton, bvh.rotations(), bvh.root_positions(), bvh.fps,
                                 bvh.translations())
    np.testing.assert_allclose(rebuilt.rotations(), bvh.rotations(), atol=1e-9)
    np.testing.assert_allclose(rebuilt.positions(), bvh.positions(), atol=1e-6)
    assert rebuilt.frame_time == pytest.approx(1 / 30)


def test_from_rotations_gives_other_positions_their_offset():
    bvh = read_bvh(FIXTURES / "dataset-2_raise-up-left-hand_active_009.bvh")
    rebuilt = BVH.from_rotations(bvh.skeleton, bvh.rotations(), bvh.root_positions(), 20)
    np.testing.assert_allclose(rebuilt.translations()[:, 1:], np.broadcast_to(
        bvh.skeleton.offsets[1:], rebuilt.translations()[:, 1:].shape))
    np.testing.assert_allclose(rebuilt.root_positions(), bvh.root_positions())
    assert rebuilt.fps == 20


def test_from_rotations_refuses_partial_rotation_channels():
    bvh = read_bvh(ODD_LAYOUT)
    with pytest.raises(ValueError, match="knee"):
        BVH.from_rotations(bvh.skeleton, bvh.rotations(), bvh.root_positions(), 30)


def test_write_to_path(tmp_path, genea_text):
    bvh = read_bvh(genea_text)
    text = write_bvh(bvh, tmp_path / "out.bvh")
    assert (tmp_path / "out.bvh").read_text() == text
    assert_round_trip(read_bvh(tmp_path / "out.bvh"))


def test_subset_keeps_channel_values(genea_text):
    bvh = read_bvh(genea_text)
    upper = bvh.subset(["Hips", "Spine", "RightArm"])
    assert upper.skeleton.names == ("Hips", "Spine", "RightArm")
    np.testing.assert_array_equal(upper.skeleton.parents, [-1, 0, 1])
    np.testing.assert_array_equal(upper.values, np.concatenate(
        [bvh.values[:, 0:9], bvh.values[:, 12:15]], axis=1))
    assert_round_trip(upper)


def replace_line(text: str, line: int, new: str | None) -> str:
    lines = text.splitlines()
    if new is None:
        del lines[line - 1]
    else:
        lines[line - 1] = new
    return "\n".join(lines) + "\n"


FRAME = "1.5 92.0 -3.25 0 0 0 0 0 0 0 0 0 90 0 0 0 0 0"

MALFORMED = {
    # name: (line to change, its new text or None to delete, expected error line, message part)
    "truncated motion": (44, None, 44, "ends after 2 frames"),
    "short frame": (43, FRAME.rsplit(" ", 2)[0], 43, "frame 2 has 16 values, the hierarchy declares 18"),
    "long frame": (42, FRAME + " 7", 42, "frame 1 has 19 values"),
    "unknown channel": (9, "CHANNELS 3 Zrotation Xrotaton Yrotation", 9, "unknown channel name 'Xrotaton'"),
    "channel count": (5, "CHANNELS 5 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                      5, "declares 5 channels but names 6"),
    "nan": (43, FRAME.replace("90", "nan"), 43, "RightArm Zrotation is nan"),
    "inf": (43, FRAME.replace("92.0", "-inf"), 43, "Hips Yposition is -inf"),
    "not a number": (43, FRAME.replace("90", "9O"), 43, "'9O', not a number"),
    "missing brace": (7, "", 8, "expected '{'"),
    "stray brace": (38, "}\n}", 39, "expected 'MOTION' after the hierarchy, found '}'"),
    "unclosed hierarchy": (38, "", 39, "MOTION inside the hierarchy"),
    "bad keyword": (8, "OFSET 0 10 0", 8, "unexpected 'OFSET 0 10 0'"),
    "short offset": (8, "OFFSET 0 10", 8, "OFFSET needs three finite numbers"),
    "no offset": (8, None, 6, "joint 'Spine' has no OFFSET"),
    "duplicate name": (10, "JOINT Spine", 10, "'Spine' is used twice"),
    "bad frames header": (40, "Frames: three", 40, "expected 'Frames: <int>'"),
    "bad frame time": (41, "Frame Time: 0", 41, "Frame Time must be a positive"),
    "extra frame": (44, FRAME + "\n" + FRAME, 45, "frame 4 found"),
    "no hierarchy": (1, "HIERARCY", 1, "expected 'HIERARCHY'"),
}


@pytest.mark.parametrize("case", MALFORMED, ids=list(MALFORMED))
def test_malformed_raises_with_line(genea_text, case):
    line, new, expected_line, message = MALFORMED[case]
    with pytest.raises(BVHError) as info:
        read_bvh(replace_line(genea_text, line, new))
    assert info.value.line == expected_line, str(info.value)
    assert message in str(info.value)
    assert str(info.value).startswith(f"line {expected_line}: ")


def test_error_names_the_file(tmp_path, genea_text):
    path = tmp_path / "clip.bvh"
    path.write_text(genea_text.replace("Frames: 3", "Frames: 4"))
    with pytest.raises(BVHError, match=r"clip\.bvh: line 45: the motion block ends after 3 frames"):
        read_bvh(path)


def test_file_ending_in_hierarchy(genea_text):
    text = "\n".join(genea_text.splitlines()[:20])
    with pytest.raises(BVHError, match="line 21: the file ends"):
        read_bvh(text)


def test_zero_frames(genea_text):
    text = "\n".join(genea_text.splitlines()[:39]) + "\nFrames: 0\nFrame Time: 0.05\n"
    bvh = read_bvh(text)
    assert bvh.values.shape == (0, 18)
    assert_round_trip(bvh)
