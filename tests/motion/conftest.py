from pathlib import Path

import pytest

FIXTURES = Path(__file__).parents[1] / "fixtures" / "bvh"


@pytest.fixture
def fixtures_dir() -> Path:
    return FIXTURES


@pytest.fixture
def genea_text() -> str:
    return (FIXTURES / "genea_style.bvh").read_text()
