"""The page's directing controls (issue 41) against the real service, in headless Chromium: the style
menu lists the model's styles, and Continue sends the next audio from where the answer ended."""
from __future__ import annotations

import numpy as np

from test_web_ui import generate


def first_and_last(page) -> tuple[np.ndarray, np.ndarray]:
    frames = page.evaluate("window.bodyformer.page.answer.samples[0].frames")
    return np.asarray(frames[0]), np.asarray(frames[-1])


def jump(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(np.abs((a * b).sum(-1)) - 1).max())


def test_continue_goes_on_from_the_last_frame(page, web_server):
    assert page.inner_text("#style") == "(this model names no styles)" and page.is_disabled("#style")
    assert page.is_hidden("#continue")
    generate(page, n=1)
    assert page.evaluate("document.body.dataset.state") == "ready" and page.is_visible("#continue")
    _, last = first_and_last(page)
    token = page.evaluate("window.bodyformer.page.answer.samples[0].continuation")
    page.click("#continue")  # the same audio as the next sentence, here
    page.wait_for_function("t => window.bodyformer.page.answer.samples[0].continuation !== t && "
                           "['ready', 'error'].includes(document.body.dataset.state)", arg=token, timeout=60_000)
    assert page.evaluate("document.body.dataset.state") == "ready"
    continued, _ = first_and_last(page)
    generate(page, n=1)  # the same request without Continue
    fresh, _ = first_and_last(page)
    assert jump(last, continued) < jump(last, fresh)
