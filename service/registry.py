"""The model registry: `model_store/<name>/<version>/` directories, their state, and leases.

Every version found is loaded; a request without a version gets the highest ready one. A
version whose files are missing or corrupt is UNAVAILABLE with the reason, and the others keep
serving. Requests hold a `Lease` on the version they resolved, so unloading or replacing a
version never pulls its sessions from under a running request: the version is retired at once
(new requests no longer see it) and its sessions close when the last lease is released.
Model names, references and which model 'default' is are runtime.store's, as for the CLI.
"""
from __future__ import annotations

import enum
import logging
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from bodyformer.runtime import store as model_store
from bodyformer.runtime.manifest import ModelFileError, ModelManifest
from bodyformer.runtime.store import DEFAULT_ALIAS, ModelRefError
from service.errors import InvalidInput, ModelNotFound, ModelNotReady

if TYPE_CHECKING:  # names for the annotations only (runtime.model would load onnxruntime here)
    import numpy as np

    from bodyformer.runtime.direction import Continuation, Direction, Latents
    from bodyformer.runtime.live_generation import LiveGeneration
    from bodyformer.runtime.model import Generation, MotionChunk
    from bodyformer.speech.features import SpeechFeatures
    from bodyformer.speech.words import Word

log = logging.getLogger(__name__)


def check_name(name: str) -> str:
    """The name itself when it is safe to join to the store's path; else InvalidInput (400)."""
    try:
        return model_store.check_name(name)
    except ModelRefError as error:
        raise InvalidInput(str(error), "model") from None


def parse_ref(ref: str) -> tuple[str, int | None]:
    """'name', 'name@3' or 'default' -> (name, version or None), as runtime.store reads it; else InvalidInput."""
    try:
        return model_store.parse_ref(ref)
    except ModelRefError as error:
        raise InvalidInput(str(error), "model") from None


class ServedModel(Protocol):
    """What the registry holds for each loaded version (bodyformer.runtime.model.GestureModel):
    the lifecycle the registry drives, and the preprocess / predict / postprocess stages the data
    plane calls. Nothing in the service uses a model otherwise."""

    manifest: ModelManifest
    engine_counts: tuple[int, int, float] | None  # the step engine's (steps, rows served, seconds in steps); None without one

    def load(self) -> None: ...

    def unload(self) -> None: ...

    def features(self, audio: np.ndarray, words: list[Word] | None = None) -> SpeechFeatures:
        """Raises WordTimingError for word timings that do not fit the audio."""
        ...

    def generate(self, features: SpeechFeatures, num_samples: int, seed: int, temperature: float,
                 direction: Direction | None = None) -> Generation: ...

    def generate_stream(self, features: SpeechFeatures, num_samples: int, seed: int, temperature: float,
                        chunk_frames: int, direction: Direction | None = None) -> Iterator[MotionChunk]: ...

    def live(self, source_rate: int, num_samples: int, seed: int, temperature: float, lookahead_seconds: float,
             chunk_frames: int, direction: Direction | None = None) -> LiveGeneration: ...

    # directing (runtime.direction): raise DirectionError naming the field at fault
    continuation_frames: int  # the last frames a continuation token holds

    def latents(self, num_samples: int, seed: int, temperature: float, direction: Direction | None = None
                ) -> Latents: ...

    def continuation(self, token: str) -> Continuation: ...

    def style_latent(self, clip: bytes) -> np.ndarray: ...

    def continuation_tokens(self, tail: np.ndarray, latents: Latents) -> list[str]: ...

    def quaternions(self, rotations: np.ndarray) -> np.ndarray: ...

    def bvh(self, rotations: np.ndarray) -> str: ...

    def glb(self, rotations: np.ndarray, seeds: list[int], extras: dict) -> bytes: ...

    def vrma(self, rotations: np.ndarray, seed: int, extras: dict) -> bytes:
        """Raises ValueError for a skeleton without the humanoid bones VRM requires."""
        ...


ModelFactory = Callable[..., ServedModel]  # factory(directory, threads=...), like GestureModel


class State(str, enum.Enum):
    LOADING = "LOADING"
    READY = "READY"
    UNAVAILABLE = "UNAVAILABLE"  # files missing or corrupt: `reason` says which
    UNLOADED = "UNLOADED"


@dataclass(eq=False)
class ModelVersion:
    name: str
    version: int
    directory: Path
    state: State = State.UNLOADED
    reason: str = "not loaded"
    model: ServedModel | None = None  # while READY (or draining)
    manifest: ModelManifest | None = None  # kept after unloading, for listings
    leases: int = 0
    retired: bool = False  # unload or replacement asked; close when leases reach 0


@dataclass
class ModelEntry:
    name: str
    versions: dict[int, ModelVersion] = field(default_factory=dict)

    def serving(self) -> ModelVersion | None:
        """The highest READY version: the one a request without a version gets."""
        ready = [v for v in self.versions.values() if v.state is State.READY]
        return max(ready, key=lambda v: v.version) if ready else None

    def reason(self) -> str:
        if not self.versions:
            return "no version directories"
        return "; ".join(f"version {v.version}: {v.state.value.lower()} ({v.reason})"
                         for v in sorted(self.versions.values(), key=lambda v: v.version))


class Lease:
    """A request's hold on one model version; release it exactly once (a context manager)."""

    def __init__(self, registry: "Registry", version: ModelVersion) -> None:
        self._registry, self.version = registry, version
        self._released = False

    @property
    def model(self) -> ServedModel:
        # set while leased: a version closes its model only once its last lease is released
        return self.version.model

    def release(self) -> None:
        if not self._released:
            self._released = True
            self._registry._release(self.version)

    def __enter__(self) -> "Lease":
        return self

    def __exit__(self, *exc_info) -> None:
        self.release()


class Registry:
    """A plain name -> versions map over the store; thread-safe (loads run on worker threads)."""

    def __init__(self, store: Path, default_model: str | None, model_factory: ModelFactory,
                 onnx_threads: int = 1) -> None:
        self.store = Path(store)
        self._default = default_model
        self._factory = model_factory  # GestureModel(directory, threads=...): injected for tests
        self._threads = onnx_threads
        self._models: dict[str, ModelEntry] = {}
        self._lock = threading.Lock()

    # --- discovery -------------------------------------------------------------------------
    def index(self) -> list[ModelEntry]:
        """Rescan the store: new models and versions appear UNLOADED; vanished ones are retired."""
        found = self._scan()
        with self._lock:
            for name in list(self._models):
                if name not in found:
                    for version in self._models.pop(name).versions.values():
                        self._retire(version, "its directory was removed")
            for name, versions in found.items():
                entry = self._models.setdefault(name, ModelEntry(name))
                for number in list(entry.versions):
                    if number not in versions:
                        self._retire(entry.versions.pop(number), "its directory was removed")
                for number, directory in versions.items():
                    entry.versions.setdefault(number, ModelVersion(name, number, directory))
            return self.entries()

    def _scan(self) -> dict[str, dict[int, Path]]:
        return model_store.scan_store(self.store)

    def entries(self) -> list[ModelEntry]:
        return [self._models[name] for name in sorted(self._models)]

    # --- names -----------------------------------------------------------------------------
    def default_name(self) -> str | None:
        return model_store.default_model_name(sorted(self._models), self._default)

    def entry(self, name: str) -> ModelEntry:
        """The entry for a name or 'default' (already checked by parse_ref)."""
        if name == DEFAULT_ALIAS:
            resolved = self.default_name()
            if resolved is None:
                raise ModelNotReady(DEFAULT_ALIAS, f"the model store {self.store} holds no model yet")
            name = resolved
        entry = self._models.get(name)
        if entry is None:
            raise ModelNotFound(name)
        return entry

    def find(self, ref: str) -> tuple[ModelEntry, ModelVersion | None]:
        """(entry, the version a request for `ref` would get, or None if none is ready)."""
        name, number = parse_ref(ref)
        with self._lock:
            entry = self.entry(name)
            if number is None:
                return entry, entry.serving()
            version = entry.versions.get(number)
            if version is None:
                raise ModelNotFound(f"{entry.name}@{number}")
            return entry, (version if version.state is State.READY else None)

    def acquire(self, ref: str) -> Lease:
        """A lease on the version `ref` resolves to; ModelNotFound / ModelNotReady otherwise."""
        name, number = parse_ref(ref)
        with self._lock:
            entry = self.entry(name)
            if number is None:
                version = entry.serving()
                if version is None:
                    raise ModelNotReady(entry.name, entry.reason())
            else:
                version = entry.versions.get(number)
                if version is None:
                    raise ModelNotFound(f"{entry.name}@{number}")
                if version.state is not State.READY:
                    raise ModelNotReady(f"{entry.name}@{number}", version.reason)
            version.leases += 1
            return Lease(self, version)

    def ready(self) -> tuple[bool, str]:
        """Whether the default model can serve, and why not."""
        name = self.default_name()
        if name is None:
            return False, f"the model store {self.store} holds no model yet; add one and POST /v2/repository/index"
        entry = self._models.get(name)
        if entry is None:
            return False, f"the default model {name!r} is not in the model store {self.store}"
        if entry.serving() is None:
            return False, f"the default model {name!r} is not ready: {entry.reason()}"
        return True, ""

    # --- lifecycle -------------------------------------------------------------------------
    def load(self, name: str) -> ModelEntry:
        """Rescan, then load every version of `name` that is not READY. Runs on a worker thread.

        Versions already serving keep serving while the new ones load; a request arriving
        meanwhile gets the highest version that is READY at that moment.
        """
        check_name(name)
        self.index()
        with self._lock:
            entry = self.entry(name)
            todo = []
            for number, old in entry.versions.items():
                if old.state in (State.UNLOADED, State.UNAVAILABLE):
                    # A fresh object: requests still leasing the old one keep it until they finish.
                    todo.append(ModelVersion(entry.name, number, old.directory, State.LOADING, "loading",
                                             manifest=old.manifest))
            for version in todo:
                entry.versions[version.version] = version
        for version in todo:
            self._load_version(version)
        return entry

    def _load_version(self, version: ModelVersion) -> None:
        try:
            model = self._factory(version.directory, threads=self._threads)
            model.load()
        except ModelFileError as error:
            state, reason, model = State.UNAVAILABLE, f"{error.path}: {error.reason}", None
        except Exception as error:  # a corrupt graph fails inside onnxruntime with its own types
            log.exception("loading %s@%d failed", version.name, version.version)
            state, reason, model = State.UNAVAILABLE, f"{type(error).__name__}: {error}", None
        else:
            state, reason = State.READY, ""
        with self._lock:
            version.model, version.state, version.reason = model, state, reason
            if model is not None:
                version.manifest = model.manifest
            if version.retired:  # unloaded or removed while it was loading
                self._retire(version, "unloaded while loading")
        log.info("model %s@%d: %s %s", version.name, version.version, state.value, reason)

    def load_all(self) -> None:
        for entry in self.index():
            self.load(entry.name)

    def unload(self, name: str) -> ModelEntry:
        check_name(name)
        with self._lock:
            entry = self.entry(name)
            for version in entry.versions.values():
                self._retire(version, "unloaded")
            return entry

    def unload_all(self) -> None:
        with self._lock:
            for entry in self._models.values():
                for version in entry.versions.values():
                    self._retire(version, "server stopped")

    def _retire(self, version: ModelVersion, reason: str) -> None:
        """Take a version out of service now; close it when its last lease is released (locked)."""
        if version.state is State.READY:
            version.state, version.reason = State.UNLOADED, reason
        version.retired = True
        self._close_if_idle(version)

    def _release(self, version: ModelVersion) -> None:
        with self._lock:
            version.leases -= 1
            self._close_if_idle(version)

    @staticmethod
    def _close_if_idle(version: ModelVersion) -> None:
        if version.retired and version.leases == 0 and version.model is not None:
            version.model.unload()
            version.model = None
