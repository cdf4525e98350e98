"""A tiny demo corpus built once per session from the fixture clips (tests/fixtures/data)."""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from bodyformer.data.corpus_builder import CorpusConfig, build_corpus

CLIPS = Path(__file__).resolve().parents[1] / "fixtures" / "data" / "bandai-namco"


@pytest.fixture(scope="session")
def clips_dir() -> Path:
    return CLIPS


@pytest.fixture(scope="session")
def build_small() -> Callable[[Path, int], Path]:
    """Builds about 72 s in three recordings of 20-25 s (one each for train, val and test)."""
    def build(out: Path, seed: int = 0) -> Path:
        build_corpus(CorpusConfig(source=CLIPS, out=out, hours=0.02, seed=seed, recording_seconds=(20.0, 25.0)),
                     progress=False)
        return out
    return build


@pytest.fixture(scope="session")
def corpus(tmp_path_factory: pytest.TempPathFactory, build_small) -> Path:
    return build_small(tmp_path_factory.mktemp("corpus"))
