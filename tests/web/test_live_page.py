"""The page's Record button animates the skeletons live: Chromium with a fake microphone playing the
espeak-ng speech fixture streams it to the live WebSocket and poses the skeletons frame by frame."""
from __future__ import annotations


def test_record_animates_the_skeletons_while_you_speak(speaking_page):
    page = speaking_page
    page.click("#record")
    page.wait_for_function("window.bodyformer.live && window.bodyformer.live.frames >= 20", timeout=20_000)
    first = page.evaluate("window.bodyformer.view.shownFrame")
    page.wait_for_function(f"window.bodyformer.view.shownFrame >= {first + 20}", timeout=10_000)  # a second more
    assert page.is_visible("#view")
    assert page.evaluate("window.bodyformer.view.samples[0].frames.length") > first
    # the skeleton moves: its joints are not where they were a second ago
    moved = page.evaluate("""() => new Promise((resolve) => {
        const joints = () => window.bodyformer.view.figures[0].joints.map((m) => m.position.toArray()).flat();
        const before = joints();
        setTimeout(() => resolve(joints().some((v, i) => Math.abs(v - before[i]) > 1e-4)), 1000);
    })""")
    assert moved
    assert page.text_content("#live-status").startswith("live: ")
    page.click("#record")
    page.wait_for_function("document.getElementById('live-status').textContent.endsWith('ended')", timeout=15_000)
    page.wait_for_function("document.getElementById('record-status').textContent.startsWith('recorded')")
    assert page.is_hidden("#error")
