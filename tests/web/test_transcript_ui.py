"""The page's transcript box and the word-timing warnings, in headless Chromium on the real service."""
from __future__ import annotations

import json

from conftest import SPEECH
from test_web_ui import generate


def test_a_transcript_is_aligned_by_the_service(page):
    page.fill("#transcript", "Hello there. Goodbye, my friend, see you tomorrow!")
    generate(page, words=None)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    assert "word times aligned by the service from the transcript" in page.inner_text("#timeline-note")
    assert page.locator("#word-warnings").is_hidden()


def test_repairs_the_service_made_are_listed(page, tmp_path):
    words = [{"word": w, "start": float(s), "end": float(e)} for s, e, w in
             (line.split("\t") for line in (SPEECH / "words.tsv").read_text().splitlines() if line.strip())]
    words[1]["end"] = words[1]["start"]  # a zero-length word, as Whisper writes them
    path = tmp_path / "words.json"
    path.write_text(json.dumps(words))
    generate(page, words=path)
    assert page.evaluate("document.body.dataset.state") == "ready", page.inner_text("#error")
    assert "read as json-seconds" in page.inner_text("#timeline-note")
    assert page.inner_text("#word-warnings") == ("gave 1 word of zero length time shared with their neighbours: "
                                                 "word 1 ('there')")
