"""The model store (`<store>/<name>/<version>/`) and the one resolver of model references.

Where the store is: `--store` (the `store` argument), else the environment's
BODYFORMER_MODEL_STORE, else the project's own `model_store/`, found from this package's location
so that every command works from any working directory. A reference is `name` (its highest
version), `name@version`, `default` (BODYFORMER_DEFAULT_MODEL, else the first model by name) or
the path of a version directory. The CLI and the service's registry both read references here.
"""
from __future__ import annotations

import os
import re
from pathlib import Path

from bodyformer.runtime.manifest import MANIFEST_FILE, ModelManifest

STORE_ENV = "BODYFORMER_MODEL_STORE"
DEFAULT_MODEL_ENV = "BODYFORMER_DEFAULT_MODEL"
DEFAULT_ALIAS = "default"
DEFAULT_TEXT_ENCODER = "text-encoders/all-minilm-l6-v2"  # relative to the store, shared by models
AVATARS_DIR = "avatars"  # avatars baked into the store: avatars/NAME.glb (service.avatars)
SHARED_DIRS = {"text-encoders", AVATARS_DIR}  # in the store, but not models
# A name is one path component of safe characters: no "/", no "..", no leading dot or dash.
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,127}")
_REF = re.compile(rf"(?P<name>{_NAME.pattern})(?:@(?P<version>[0-9]{{1,9}}))?")
# A checkout (or editable install) has pyproject.toml two levels above bodyformer/runtime/.
_PROJECT = Path(__file__).resolve().parents[2]


class ModelRefError(ValueError):
    """A model reference that is not `name`, `name@version`, `default` or a version directory."""


class ModelNotInStore(LookupError):
    """A well-formed reference that names no model version in the store; the message says what is there."""


def project_store() -> Path:
    """The project's `model_store/`. An installed (non-editable) package has no project around it:
    then `model_store/` of the working directory, and `resolve_model`'s errors say to set the store."""
    if (_PROJECT / "pyproject.toml").is_file():
        return _PROJECT / "model_store"
    return Path("model_store").absolute()


def store_path(store: str | Path | None = None) -> Path:
    """The store a command uses: `store` if given, else $BODYFORMER_MODEL_STORE, else the project's."""
    if store is not None:
        return Path(store)
    return Path(os.environ[STORE_ENV]) if os.environ.get(STORE_ENV) else project_store()


def check_name(name: str) -> str:
    """The name itself when it is safe to join to the store's path; else ModelRefError."""
    if not _NAME.fullmatch(name) or ".." in name:
        raise ModelRefError(f"invalid model name {name!r}: use letters, digits, '_', '-' and '.', "
                            "starting with a letter or digit, without '..'")
    return name


def parse_ref(ref: str) -> tuple[str, int | None]:
    """'name', 'name@3' or 'default' -> (name, version or None)."""
    match = _REF.fullmatch(ref)
    if not match:
        check_name(ref.split("@", 1)[0])  # names the fault precisely when it is the name
        raise ModelRefError(f"invalid model reference {ref!r}: write 'name' or 'name@version'")
    version = match["version"]
    return check_name(match["name"]), (int(version) if version is not None else None)


def text_encoder_dir(directory: str | Path, manifest: ModelManifest) -> Path:
    """The text encoder a version directory's manifest names, in the store that directory is in
    (`<store>/<name>/<version>/`): text encoders are shared by the store's models. The path is made
    absolute, not resolved: a version directory linked into a store uses that store's encoders."""
    return Path(os.path.abspath(directory)).parent.parent / manifest.text_encoder


def scan_store(store: Path) -> dict[str, dict[int, Path]]:
    """Every model in `store` and its integer version directories (manifest or not), by name."""
    if not store.is_dir():
        return {}
    found: dict[str, dict[int, Path]] = {}
    for model_dir in sorted(store.iterdir()):
        if not model_dir.is_dir() or model_dir.name in SHARED_DIRS or not _NAME.fullmatch(model_dir.name) \
                or ".." in model_dir.name:
            continue
        found[model_dir.name] = {int(d.name): d for d in model_dir.iterdir() if d.is_dir() and d.name.isdigit()}
    return found


def default_model_name(names: list[str], configured: str | None) -> str | None:
    """The model 'default' stands for: the configured one, else the first of `names` by name."""
    if configured:
        return configured
    return min(names) if names else None


def resolve_model(ref: str | Path = DEFAULT_ALIAS, store: str | Path | None = None,
                  default_model: str | None = None) -> Path:
    """The version directory `ref` names: a version directory's path, or `name`, `name@version` or
    `default` in the store (see `store_path`). `default_model` overrides $BODYFORMER_DEFAULT_MODEL.
    A name without a version gets its highest version that has a manifest."""
    path = Path(ref)
    if (path / MANIFEST_FILE).is_file():
        return path
    text = str(ref)
    if os.sep in text or (os.altsep and os.altsep in text):  # a path, not a name: a model's folder?
        if not path.is_dir():
            raise ModelNotInStore(f"{text}: no such directory; give a model version directory "
                                  "(model_store/NAME/VERSION) or a model name")
        root, name, version = path.parent, path.name, None
    else:
        name, version = parse_ref(text)
        root = store_path(store)
    models = {n: {v: d for v, d in versions.items() if (d / MANIFEST_FILE).is_file()}
              for n, versions in scan_store(root).items()}
    if name == DEFAULT_ALIAS:
        configured = default_model if default_model is not None else os.environ.get(DEFAULT_MODEL_ENV)
        name = default_model_name(sorted(models), configured)
        if name is None:
            raise ModelNotInStore(f"the model store {root} holds no model: {_where_hint()}")
    if name not in models:
        known = ", ".join(sorted(models)) or "none"
        raise ModelNotInStore(f"model {name!r} not found in the model store {root} (models: {known}); "
                              f"{_where_hint()}")
    versions = models[name]
    if not versions:
        raise ModelNotInStore(f"model {name!r} in {root} has no version directory with a {MANIFEST_FILE}")
    if version is None:
        return versions[max(versions)]
    if version not in versions:
        listed = ", ".join(str(v) for v in sorted(versions))
        raise ModelNotInStore(f"model '{name}@{version}' not found: {name} has versions {listed}")
    return versions[version]


def _where_hint() -> str:
    hint = f"pass --store DIR or set {STORE_ENV}"
    if not (_PROJECT / "pyproject.toml").is_file():
        hint += " (this bodyformer is installed outside its project, so the default store is ./model_store)"
    return hint
