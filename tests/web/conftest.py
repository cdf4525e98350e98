"""Fixtures for the browser tests of the page at `/`: the real service on a random-weight model (and,
for the README screenshot, on the repository's default model),
and headless Debian Chromium driven by Playwright (from PyPI; never Playwright's own browser).

The page's static files are built by `cd web && npm ci && npm run build` into service/static/
(committed). Chromium: `tests/web/install-browser.sh` (apt-get install chromium).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest
from toolcheck import tool_unavailable

ROOT = Path(__file__).parents[2]
STATIC = ROOT / "service" / "static"
SPEECH = ROOT / "tests" / "fixtures" / "speech"
CHROMIUM = os.environ.get("BODYFORMER_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",  # a fake microphone
    "--autoplay-policy=no-user-gesture-required",
]

sys.path.insert(0, str(ROOT / "tests" / "service"))  # servicekit: the shared LiveServer


def _export(store: Path) -> None:
    from servicekit import export_model
    export_model(store, name="demo")
    encoders = store / "text-encoders"
    if not encoders.exists():  # word timings need the shared text encoder
        encoders.symlink_to(ROOT / "model_store" / "text-encoders", target_is_directory=True)


@pytest.fixture(scope="session")
def web_server(tmp_path_factory):
    """The real service (create_app over a one-model store), with the page at `/ui/` (`/` redirects there)."""
    if not (STATIC / "index.html").exists():
        pytest.fail("service/static/index.html is missing: run `cd web && npm ci && npm run build`")
    from servicekit import LiveServer, settings_for

    store = tmp_path_factory.mktemp("web_store")
    _export(store)
    live = LiveServer(settings_for(store))
    live.wait_ready()
    yield live
    live.stop()


@pytest.fixture(scope="session")
def browser(driver):
    yield from _chromium(driver)


@pytest.fixture(scope="session")
def speaking_browser(driver):
    """Chromium whose fake microphone plays the espeak-ng speech fixture (looped), for the live page."""
    yield from _chromium(driver, f"--use-file-for-fake-audio-capture={SPEECH / 'speech_16k.wav'}")


@pytest.fixture(scope="session")
def driver():
    """Playwright, once per session: its sync API runs one instance per thread, for every browser."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        tool_unavailable("playwright is not installed (pip install playwright)")
    if not Path(CHROMIUM).exists():
        tool_unavailable(f"no Chromium at {CHROMIUM}: run tests/web/install-browser.sh")
    with sync_playwright() as playwright:
        yield playwright


def _chromium(driver, *flags: str):
    """Debian's Chromium with CHROMIUM_FLAGS and `flags`; launch() gives it a fresh, empty profile."""
    browser = driver.chromium.launch(executable_path=CHROMIUM, headless=True, args=[*CHROMIUM_FLAGS, *flags])
    yield browser
    browser.close()


@pytest.fixture(scope="session")
def default_model_server():
    """The real service over the repository's own model_store/: the default model, as a user meets it."""
    from servicekit import LiveServer, settings_for

    live = LiveServer(settings_for(ROOT / "model_store"))
    live.wait_ready()
    yield live
    live.stop()


def _open_page(browser, server):
    """A fresh browser page on the server's `/`, once the model list has loaded; JavaScript errors fail the test."""
    context = browser.new_context(viewport={"width": 1280, "height": 1000}, accept_downloads=True,
                                  base_url=f"http://127.0.0.1:{server.port}")
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto("/")
    page.wait_for_function("document.getElementById('model').options.length > 1")
    yield page
    context.close()
    assert not errors, f"JavaScript errors on the page: {errors}"


@pytest.fixture()
def page(browser, web_server):
    yield from _open_page(browser, web_server)


@pytest.fixture()
def speaking_page(speaking_browser, web_server):
    yield from _open_page(speaking_browser, web_server)


@pytest.fixture()
def default_model_page(browser, default_model_server):
    yield from _open_page(browser, default_model_server)
