"""The service's configuration: environment variables (BODYFORMER_*) and `bodyformer serve` flags.

Nothing reads the environment at import: `Settings()` is built by the CLI (or a test) and
handed to `create_app(settings)`.
"""
from __future__ import annotations

import os
from pathlib import Path

from pydantic import Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from bodyformer.runtime.avatar import AvatarLimits
from bodyformer.runtime.store import project_store
from bodyformer.speech.bounded_json import WORD_LIMITS, JsonLimits

MIB = 1024 * 1024
AVATAR_LIMITS = AvatarLimits()
# Live streams a core holds on time, for the default max_live_streams: 16 of the 5 s clip held on time on
# this project's 2-core machine (the README's Speed table, bench/engine_bench.py). The long stream of
# issue 43 held 1 on time on those cores under other load (docs/lab/live-streams.md): measure yours with
# bench/engine_bench.py --parts live and set live_streams_per_core (BODYFORMER_LIVE_STREAMS_PER_CORE).
LIVE_STREAMS_PER_CORE = 8.0


def usable_cores() -> float:
    """The cores this process may use: those its CPU affinity allows, fewer where its cgroup's CPU quota
    (cgroup v2 cpu.max: a container's CPU limit) allows less."""
    cores = float(len(os.sched_getaffinity(0)))
    try:
        quota, period = Path("/sys/fs/cgroup/cpu.max").read_text().split()
        if quota != "max":
            cores = min(cores, int(quota) / int(period))
    except (OSError, ValueError):  # no cgroup v2 file, or none readable: the affinity's count
        pass
    return cores


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="BODYFORMER_", protected_namespaces=())

    host: str = "0.0.0.0"
    port: int = Field(8000, ge=0, le=65535)
    grpc_host: str = "[::]"
    grpc_port: int = Field(50051, ge=0, le=65535)  # 0: pick a free port (tests)

    # BODYFORMER_MODEL_STORE, else the project's model_store/ from any working directory (runtime.store).
    model_store: Path = Field(default_factory=project_store)
    # The model the name "default" stands for; None: the first by name (runtime.store.default_model_name).
    default_model: str | None = None
    # Repository control (/v2/repository/...) needs this as a Bearer token; None disables it.
    admin_token: SecretStr | None = None

    # Limits, all checked before any work starts.
    max_request_bytes: int = Field(32 * MIB, gt=0)  # a REST body or a gRPC message (413 / RESOURCE_EXHAUSTED)
    # A unary gRPC answer holds every frame of every sample; longer ones belong on GenerateStream.
    grpc_max_send_bytes: int = Field(256 * MIB, gt=0)
    max_audio_seconds: float = Field(120.0, gt=0)
    max_num_samples: int = Field(8, gt=0)
    max_temperature: float = Field(2.0, gt=0)
    # Generations admitted at once (running or waiting for an inference thread); beyond it 429.
    max_concurrent_generations: int = Field(4, gt=0)
    retry_after_seconds: int = Field(1, ge=0)
    request_timeout_seconds: float = Field(120.0, gt=0)  # a gRPC deadline may shorten it
    # JSON a client sends (word timings, the JSON body, live text messages) is measured before it is
    # parsed and refused past these, naming the field (bodyformer.speech.bounded_json): a words
    # document's size (REST `words`, gRPC `words_data`), and any document's nesting and items.
    max_words_bytes: int = Field(WORD_LIMITS.max_bytes, gt=0)
    max_json_depth: int = Field(WORD_LIMITS.max_depth, gt=0, le=200)  # json.loads recurses once a level
    max_json_items: int = Field(WORD_LIMITS.max_items, gt=0)  # array items and object members
    # Users' avatars (service.avatars): an upload's size (the request body limit admits it beside the
    # audio), a GLB's nodes (5,000 admits a MetaHuman with its face), a BVH's joints, and how many
    # parsed avatars (and their retargetings) are kept by content hash, and how many bytes of files.
    max_avatar_bytes: int = Field(AVATAR_LIMITS.max_bytes, gt=0)
    max_avatar_nodes: int = Field(AVATAR_LIMITS.max_nodes, gt=0)
    max_avatar_bvh_joints: int = Field(AVATAR_LIMITS.max_bvh_joints, gt=0)
    avatar_cache_size: int = Field(16, gt=0)
    avatar_cache_bytes: int = Field(256 * MIB, gt=0)  # the cached avatars' files together (GLB answers write them back)

    # Inference runs on this many threads, off the event loop; each onnxruntime session gets
    # `onnx_threads` intra-op threads, and numpy's BLAS as many, so the two multiply to the cores used.
    inference_threads: int = Field(2, gt=0)
    onnx_threads: int = Field(1, gt=0)
    stream_chunk_frames: int = Field(10, gt=0)  # 0.5 s at 20 fps
    # One batched decoder step for every generation of a model (bodyformer.runtime.step_engine); off, each
    # generation steps alone (for comparison). On, a generation's thread mostly waits for the engine, so
    # the inference threads are at least max_concurrent_generations and the live ones max_live_streams.
    step_engine: bool = True

    # Live streams (GenerateLive, the /live WebSocket): held at once (beyond it RESOURCE_EXHAUSTED / 429),
    # how long one may go without sending anything, the lookahead a start without one gets and the
    # most a start may ask for, and the longest stream. max_live_streams, where not given, is computed at
    # start-up: the usable cores (usable_cores) times live_streams_per_core, at least 1.
    max_live_streams: int | None = Field(None, gt=0)
    live_streams_per_core: float = Field(LIVE_STREAMS_PER_CORE, gt=0)
    live_idle_timeout_seconds: float = Field(10.0, gt=0)
    live_lookahead_seconds: float = Field(0.5, gt=0)
    max_lookahead_seconds: float = Field(5.0, gt=0)
    max_live_seconds: float = Field(3600.0, gt=0)
    live_chunk_frames: int = Field(2, gt=0)  # frames go out as soon as they are made: 0.1 s at 20 fps
    # The frames of a live stream's window for every model, instead of each manifest's encoder_context_frames
    # (issue 43): to try a bounded encoder cost on a model trained without one. None: each model's own.
    live_encoder_context_frames: int | None = Field(None, gt=0)
    # A live stream that falls further behind its audio's real time than this only takes its events in
    # until it is back within it, then skips to the present (issue 43): its latency cannot run away.
    live_max_lag_seconds: float = Field(1.0, gt=0)

    # On SIGTERM: readiness goes false, then in-flight requests and streams get this long.
    shutdown_grace_seconds: float = Field(30.0, ge=0)
    log_level: str = "INFO"

    @property
    def max_body_bytes(self) -> int:
        """A whole REST body or gRPC message: the request's own limit, and an avatar beside it (base64
        in a JSON body is 4/3 its size)."""
        return self.max_request_bytes + self.max_avatar_bytes * 4 // 3 + 4

    def avatar_limits(self) -> AvatarLimits:
        return AvatarLimits(self.max_avatar_bytes, self.max_avatar_nodes, self.max_avatar_bvh_joints)

    @model_validator(mode="after")
    def _live_streams_from_cores(self) -> Settings:
        if self.max_live_streams is None:
            self.max_live_streams = max(1, int(usable_cores() * self.live_streams_per_core))
        return self

    def json_limits(self, max_bytes: int | None = None) -> JsonLimits:
        """The limits on one client document of at most `max_bytes` (None: a words document's)."""
        return JsonLimits(max_bytes or self.max_words_bytes, self.max_json_depth, self.max_json_items)
