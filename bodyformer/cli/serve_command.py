"""`bodyformer serve`: the REST (default port 8000) and gRPC (50051) service in one process.

Every option is also an environment variable, BODYFORMER_<OPTION> (e.g. BODYFORMER_MODEL_STORE);
a flag given here wins over the environment.
"""
from __future__ import annotations

import argparse
import sys

# flag -> (Settings field, type, help)
_OPTIONS = {
    "--host": ("host", str, "REST listen address (default 0.0.0.0)"),
    "--port": ("port", int, "REST port (default 8000)"),
    "--grpc-host": ("grpc_host", str, "gRPC listen address (default [::])"),
    "--grpc-port": ("grpc_port", int, "gRPC port (default 50051)"),
    "--model-store": ("model_store", str, "model store directory: <name>/<version>/ (default: the project's "
                                          "model_store/, from any working directory)"),
    "--default-model": ("default_model", str, "the model 'default' stands for (default: the first by name)"),
    "--admin-token": ("admin_token", str, "Bearer token for /v2/repository (prefer BODYFORMER_ADMIN_TOKEN: "
                                          "flags show in ps); unset: repository control is disabled"),
    "--max-concurrent": ("max_concurrent_generations", int, "generations admitted at once; beyond: 429"),
    "--inference-threads": ("inference_threads", int, "threads running inference (default 2)"),
    "--onnx-threads": ("onnx_threads", int, "onnxruntime intra-op threads per session (default 1)"),
    "--max-audio-seconds": ("max_audio_seconds", float, "longest audio accepted (default 120)"),
    "--max-num-samples": ("max_num_samples", int, "most samples per request (default 8)"),
    "--request-timeout": ("request_timeout_seconds", float, "deadline per request in seconds (default 120)"),
    "--step-engine": ("step_engine", str, "on: one batched decoder step for all generations (default); off: each alone"),
    "--max-live-streams": ("max_live_streams", int, "live streams at once; beyond: RESOURCE_EXHAUSTED (default: "
                                                    "the usable cores x BODYFORMER_LIVE_STREAMS_PER_CORE, 8)"),
    "--live-encoder-context-frames": ("live_encoder_context_frames", int,
                                      "frames of a live stream's window for every model, instead of each "
                                      "manifest's encoder_context_frames (default: the manifest's)"),
    "--log-level": ("log_level", str, "DEBUG, INFO, WARNING (default INFO)"),
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    for flag, (dest, kind, help_text) in _OPTIONS.items():
        parser.add_argument(flag, dest=dest, type=kind, default=None, help=help_text)


def run(args: argparse.Namespace) -> int:
    from pydantic import ValidationError

    from service.server import run as run_server
    from service.settings import Settings

    given = {dest: getattr(args, dest) for dest, _, _ in _OPTIONS.values() if getattr(args, dest) is not None}
    try:
        settings = Settings(**given)
    except ValidationError as error:
        print(f"bodyformer serve: invalid settings:\n{error}", file=sys.stderr)
        return 2
    run_server(settings)
    return 0
