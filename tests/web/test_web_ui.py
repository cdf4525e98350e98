"""The page at `/` against the real service, in headless Chromium: upload speech and words,
watch N skeletons move in sync with the audio, download BVH and JSON, see the API's errors."""
from __future__ import annotations

import io
import json
import os
from pathlib import Path

import numpy as np
from PIL import Image

from bodyformer.motion import forward_kinematics, read_bvh
from bodyformer.motion.rotations import quaternion_to_matrix

from servicekit import SPEECH  # tests/service, on sys.path through this folder's conftest.py

ROOT = Path(__file__).resolve().parents[2]

N = 3
SEED = 11
# Tests never write tracked files: the screenshot goes to a temporary file unless `make screenshot`
# names the README's image (docs/images/web-ui.png) here.
SCREENSHOT_ENV = "BODYFORMER_SCREENSHOT"
SCREENSHOT_SECONDS = 6.2  # examples/speech.wav: after "come here" (5.3 s), while the samples gesture


def generate(page, audio=SPEECH / "speech_16k.wav", words=SPEECH / "words_whisper.json", n=N, seed=SEED):
    page.set_input_files("#audio-file", str(audio))
    if words:
        page.set_input_files("#words-file", str(words))
    page.fill("#num-samples", str(n))
    page.fill("#seed", str(seed))
    page.click("#generate")
    page.wait_for_function("['ready', 'error'].includes(document.body.dataset.state)", timeout=60_000)


def canvas_strips(page, n: int) -> list[np.ndarray]:
    """The 3D view as N vertical strips (the skeletons stand side by side), as float arrays."""
    image = np.asarray(Image.open(io.BytesIO(page.locator("#view").screenshot())).convert("RGB"), dtype=np.float32)
    return np.array_split(image, n, axis=1)


def answer_joints(page) -> list[str]:
    return page.evaluate("window.bodyformer.page.answer.joints")


def seek(page, seconds: float) -> None:
    page.evaluate("t => window.bodyformer.player.seek(t)", seconds)
    page.wait_for_function("t => Math.abs(document.getElementById('audio').currentTime - t) < 0.01", arg=seconds)


def test_samples_play_in_sync_and_download(page, web_server, tmp_path):
    generate(page)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    assert page.locator("#error").is_hidden()
    assert page.locator("#labels > div").count() == N
    assert page.locator("#labels > div").all_inner_texts() == [f"seed {SEED + i}" for i in range(N)]
    assert page.locator("#downloads li").count() == N
    assert "as the service computed them" in page.inner_text("#timeline-note")

    # Every skeleton moves: each one's strip of the canvas changes between two frames.
    seek(page, 0.0)
    before = canvas_strips(page, N)
    seek(page, 2.5)
    assert page.inner_text("#frame").startswith("frame 51 /")
    after = canvas_strips(page, N)
    for i, (a, b) in enumerate(zip(before, after)):
        changed = np.mean(np.abs(a - b).max(axis=2) > 8)
        assert changed > 0.001, f"skeleton {i + 1} did not move ({changed:.5f} of its pixels changed)"

    # The audio plays and its clock drives the frame.
    seek(page, 0.0)
    page.click("#play")
    page.wait_for_function("document.getElementById('audio').currentTime > 1.0", timeout=15_000)
    playing = page.evaluate("({t: document.getElementById('audio').currentTime, paused: document.getElementById('audio').paused,"
                            " frame: window.bodyformer.player.lastFrame})")
    assert not playing["paused"] and playing["frame"] >= int(1.0 * 20) - 1
    page.click("#play")  # pause
    assert page.evaluate("document.getElementById('audio').paused")

    # Speed: the select sets the playback rate.
    page.select_option("#speed", "0.5")
    assert page.evaluate("document.getElementById('audio').playbackRate") == 0.5

    # Hovering a joint names it (raycasting).
    seek(page, 1.0)
    where = page.evaluate("window.bodyformer.view.screenPosition(1, 5)")  # sample 2, Head
    box = page.locator("#view").bounding_box()
    page.mouse.move(box["x"] + where["x"], box["y"] + where["y"])
    page.wait_for_selector("#tooltip:not([hidden])")
    name, _, sample = page.inner_text("#tooltip").partition(" · ")
    assert name in answer_joints(page) and sample == "sample 2"  # the Head or a joint in front of it

    # The BVH download is the server's and parses; it is sample 2's motion.
    answer = web_server.rest.post("/v1/models/default/generate", files={
        "audio": ("s.wav", (SPEECH / "speech_16k.wav").read_bytes(), "audio/wav"),
        "words": ("w.json", (SPEECH / "words_whisper.json").read_bytes(), "application/json"),
    }, data={"num_samples": str(N), "seed": str(SEED)}).json()
    with page.expect_download() as download:
        page.click("#downloads li:nth-child(2) .download-bvh")
    path = tmp_path / download.value.suggested_filename
    download.value.save_as(path)
    assert path.name == f"demo-v1-seed{SEED + 1}.bvh"
    bvh = read_bvh(path)
    assert list(bvh.skeleton.names) == answer["joints"]
    frames = np.array(answer["samples"][1]["frames"])  # [T, J, 4]
    assert len(bvh.values) == len(frames)
    np.testing.assert_allclose(bvh.rotations(), quaternion_to_matrix(frames), atol=2e-3)
    # The page's forward kinematics (JSON quaternions on the BVH's rest translations) is the project's.
    frame = 20
    seek(page, frame / 20 + 0.01)
    drawn = np.array(page.evaluate("window.bodyformer.view.jointPositions(1)"))
    expected = forward_kinematics(bvh.skeleton, bvh.rotations()[frame], bvh.root_positions()[frame], bvh.translations()[frame])
    np.testing.assert_allclose(drawn, expected, atol=0.05)  # cm; the JSON has 6 decimals

    with page.expect_download() as download:
        page.click("#downloads li:nth-child(3) .download-json")
    path = tmp_path / download.value.suggested_filename
    download.value.save_as(path)
    one = json.loads(path.read_text())
    assert [s["seed"] for s in one["samples"]] == [SEED + 2]
    assert one["samples"][0]["frames"] == answer["samples"][2]["frames"]


def test_api_error_is_shown(page, tmp_path):
    """An MP4 renamed to .wav: the service's 400 detail appears on the page."""
    fake = tmp_path / "speech.wav"
    mp4 = b"\x00\x00\x00\x20ftypisom\x00\x00\x02\x00isomiso2avc1mp41" + b"\x00\x00\x00\x08free" + b"\x00\x00\x04\x08mdat" + bytes(1024)
    fake.write_bytes(mp4)
    generate(page, audio=fake, words=None, n=1)
    assert page.evaluate("document.body.dataset.state") == "error"
    message = page.inner_text("#error")
    assert "audio could not be decoded" in message and "HTTP 400 invalid_input" in message and "field: audio" in message


def test_recorded_speech_is_sent_as_wav(page):
    """The microphone (Chromium's fake device): MediaRecorder's webm is re-encoded as WAV."""
    page.click("#record")
    page.wait_for_function("document.getElementById('record-status').textContent === 'recording…'")
    page.wait_for_timeout(1500)
    page.click("#record")
    page.wait_for_function("document.getElementById('record-status').textContent.startsWith('recorded')", timeout=15_000)
    page.fill("#num-samples", "2")
    page.click("#generate")
    page.wait_for_function("['ready', 'error'].includes(document.body.dataset.state)", timeout=60_000)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    assert page.locator("#labels > div").count() == 2
    assert "no word timings" in page.inner_text("#timeline-note")


def test_word_labels_never_overlap_on_long_speech(page, web_server):
    """30 s of fast speech: the timeline shows a 10 s window that follows the playhead, and no two
    drawn word labels overlap (each is drawn only where it fits in its word's box)."""
    page.wait_for_function("window.bodyformer && window.bodyformer.timeline")
    page.evaluate("document.getElementById('result').hidden = false")
    text = ("so", "the", "plan", "was", "fine", "today", "and", "we", "went", "home")
    words = [{"word": text[i % len(text)], "start": 0.3 * i, "end": 0.3 * i + 0.27} for i in range(100)]
    for time in (0.0, 14.2, 29.9):
        labels, view, width = page.evaluate(
            """([words, time]) => {
                 const t = window.bodyformer.timeline;
                 t.set(words, [], 30.0);
                 t.time = time;
                 t.draw();
                 return [t.labels, t.view(), t.canvas.clientWidth];
               }""", [words, time])
        assert view["span"] == 10 and view["start"] <= time <= view["start"] + view["span"]
        assert len(labels) >= 10, (width, labels)  # words of 0.27 s are wide enough to read at this zoom
        ordered = sorted(labels, key=lambda label: label["left"])
        assert all(a["right"] <= b["left"] for a, b in zip(ordered, ordered[1:])), ordered


def test_the_default_model_on_the_page_for_the_readme_screenshot(default_model_page, tmp_path):
    """The README's screenshot: the repository's default model (its highest demo version) on the
    example speech, three samples (skeletons and their mannequins), at a moment inside the gesture that
    "come here" calls for. `make screenshot` writes it over docs/images/web-ui.png."""
    page = default_model_page
    generate(page, audio=ROOT / "examples" / "speech.wav", words=ROOT / "examples" / "speech_words.json", seed=1)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    answer = page.evaluate("({model: window.bodyformer.page.answer.model, version: window.bodyformer.page.answer.version})")
    newest = max(int(p.name) for p in (ROOT / "model_store" / answer["model"]).iterdir() if p.name.isdigit())
    assert answer["version"] == newest
    assert page.evaluate("window.bodyformer.view.avatars.length") == N  # each sample's mannequin, from the VRMA answer
    seek(page, SCREENSHOT_SECONDS)
    screenshot = Path(os.environ.get(SCREENSHOT_ENV) or tmp_path / "web-ui.png")
    screenshot.parent.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(screenshot), full_page=True)
    width, height = Image.open(screenshot).size
    assert width >= 800 and height >= 600, (width, height)
