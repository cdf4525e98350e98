"""Run the service in this process: uvicorn for REST, with gRPC inside the app's lifespan."""
from __future__ import annotations

import math

import uvicorn

from bodyformer.runtime.sessions import limit_blas_threads
from service import logs
from service.app import create_app
from service.settings import Settings


class _Server(uvicorn.Server):
    """uvicorn, plus readiness going false the moment SIGTERM (or SIGINT) arrives, before it
    drains: load balancers stop sending while the requests and streams in flight finish."""

    def __init__(self, config: uvicorn.Config, on_exit) -> None:
        super().__init__(config)
        self._on_exit = on_exit

    def handle_exit(self, sig, frame) -> None:
        self._on_exit()
        super().handle_exit(sig, frame)


def run(settings: Settings) -> None:
    logs.configure(settings.log_level)
    app = create_app(settings)
    limit_blas_threads(settings.onnx_threads)  # after create_app has imported numpy and scipy
    config = uvicorn.Config(app, host=settings.host, port=settings.port, log_config=None, access_log=False,
                            lifespan="on", timeout_graceful_shutdown=math.ceil(settings.shutdown_grace_seconds),
                            ws_max_size=settings.max_body_bytes)  # a live start's avatar file is one message
    _Server(config, app.state.dataplane.begin_shutdown).run()
