"""Finding a model version directory in a model store (model_store/<name>/<version>/)."""
from __future__ import annotations

from pathlib import Path

from bodyformer.runtime.manifest import MANIFEST_FILE, ModelFileError

DEFAULT_STORE = Path("model_store")


def latest_version(store: Path, name: str) -> Path:
    """The highest integer version directory of `name` that has a manifest."""
    versions = [p for p in (store / name).glob("*") if p.name.isdigit() and (p / MANIFEST_FILE).is_file()]
    if not versions:
        raise ModelFileError(store / name, "no version directory with a manifest")
    return max(versions, key=lambda p: int(p.name))


def resolve_model(name_or_dir: str | Path, store: Path = DEFAULT_STORE) -> Path:
    """A version directory from a path to one, a path to a model's folder, or a model name in `store`."""
    path = Path(name_or_dir)
    if (path / MANIFEST_FILE).is_file():
        return path
    if path.is_dir():
        return latest_version(path.parent, path.name)
    return latest_version(store, str(name_or_dir))
