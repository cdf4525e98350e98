"""The app factory: `create_app(settings)` builds the data plane, the REST app and, in its
lifespan, the gRPC server, so one process serves both and stops both.

gRPC starts and stops inside FastAPI's lifespan because uvicorn owns the process's signals:
on SIGTERM it stops accepting, waits for HTTP requests in flight, then runs the lifespan's
shutdown, where gRPC gets its own grace period; code after `uvicorn.Server.serve()` would
never run.
"""
from __future__ import annotations

import asyncio
import logging
from contextlib import asynccontextmanager
from functools import partial
from http import HTTPStatus
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, RedirectResponse
from fastapi.staticfiles import StaticFiles
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Receive, Scope, Send

from service.api.deps import invalid_input
from service.api.routes import avatars, generate, health, live_websocket, metrics, models, repository
from service.dataplane import DataPlane
from service.errors import InvalidInput, PayloadTooLarge, ServiceError, TooManyRequests, Unauthorized, as_service_error, http_status
from service.grpc_server import GrpcServer
from service.logs import RequestContext, request_id
from service.metrics import Metrics
from service.registry import Registry
from service.settings import Settings

log = logging.getLogger(__name__)
STATIC_DIR = Path(__file__).parent / "static"


def create_app(settings: Settings, model_factory=None) -> FastAPI:
    """The whole service for `settings`; `model_factory` replaces GestureModel (tests only)."""
    if model_factory is None:
        from bodyformer.runtime.model import GestureModel

        model_factory = partial(GestureModel, step_engine=settings.step_engine,
                                encoder_context_frames=settings.live_encoder_context_frames)
    registry = Registry(settings.model_store, settings.default_model, model_factory, settings.onnx_threads)
    dataplane = DataPlane(settings, registry, Metrics())

    app = FastAPI(title="BodyFormer gesture service", version="1", lifespan=_lifespan,
                  summary="Speech in, 3D body gestures out (REST; gRPC on its own port)")
    app.state.settings, app.state.dataplane, app.state.grpc_port = settings, dataplane, None
    for router in (generate.router, live_websocket.router, models.router, avatars.router, health.router,
                   repository.router, metrics.router):
        app.include_router(router)
    # the try-it page (built from web/) under /ui, so that no API path falls through to it
    app.mount("/ui", StaticFiles(directory=STATIC_DIR, html=True), name="web")
    app.add_api_route("/", lambda: RedirectResponse("/ui/"), include_in_schema=False)

    app.add_exception_handler(ServiceError, _service_error)
    app.add_exception_handler(RequestValidationError, _validation_error)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    app.add_middleware(_BodyLimit, limit=settings.max_body_bytes)  # the audio's limit and an avatar's
    app.middleware("http")(_request_context)  # added last: outermost, so it logs every answer
    return app


@asynccontextmanager
async def _lifespan(app: FastAPI):
    settings: Settings = app.state.settings
    dataplane: DataPlane = app.state.dataplane
    grpc_server = GrpcServer(dataplane, settings)
    app.state.grpc_port = await grpc_server.start()
    log.info("serving REST on %s:%d and gRPC on %s:%d; model store %s", settings.host, settings.port,
             settings.grpc_host, app.state.grpc_port, settings.model_store)
    # Models load in the background: liveness answers at once, readiness when they are loaded.
    loading = asyncio.create_task(dataplane.load_all())
    try:
        yield
    finally:
        dataplane.begin_shutdown()
        await grpc_server.stop(settings.shutdown_grace_seconds)
        try:
            await loading
        except Exception:
            log.exception("loading the model store failed")
        await asyncio.to_thread(dataplane.close)


# --- errors: one body shape {"error", "detail", "field"} for every 4xx and 5xx ----------------
def error_response(error: ServiceError) -> JSONResponse:
    headers = {}
    if isinstance(error, TooManyRequests):
        headers["Retry-After"] = str(error.retry_after)
    if isinstance(error, Unauthorized):
        headers["WWW-Authenticate"] = "Bearer"
    return JSONResponse(error.body(), status_code=http_status(error), headers=headers)


async def _service_error(request: Request, error: ServiceError) -> JSONResponse:
    request.state.error = error.code
    return error_response(error)


async def _validation_error(request: Request, error: RequestValidationError) -> JSONResponse:
    return await _service_error(request, invalid_input(list(error.errors())))


async def _http_error(request: Request, error: StarletteHTTPException) -> JSONResponse:
    """Starlette's own 404 / 405 / 400 (unknown route, wrong method, a malformed form)."""
    code = HTTPStatus(error.status_code).phrase.lower().replace(" ", "_").replace("-", "_")
    request.state.error = code
    return JSONResponse({"error": code, "detail": str(error.detail)}, status_code=error.status_code,
                        headers=getattr(error, "headers", None))


async def _request_context(request: Request, call_next):
    """The request id (the client's X-Request-ID, or a new one; echoed back) and the log line."""
    ctx = RequestContext(request_id=request_id(request.headers.get("x-request-id")), transport="rest",
                         method=f"{request.method} {request.url.path}")
    request.state.ctx = ctx
    try:
        response = await call_next(request)
    except Exception as error:  # a bug: no handler took it; the client gets a plain 500
        log.exception("internal error in %s (request %s)", ctx.method, ctx.request_id)
        request.state.error = "internal"
        response = error_response(as_service_error(error))
    route = request.scope.get("route")
    if route is not None:  # the template, not the path: bounded and free of client data
        ctx.method = f"{request.method} {route.path}"
    response.headers["X-Request-ID"] = ctx.request_id
    failed = response.status_code >= 400
    ctx.emit("error" if failed else "ok", response.status_code, getattr(request.state, "error", None) if failed else None)
    return response


class _BodyLimit:
    """413 for a body over the limit: at once from Content-Length, else as it streams in."""

    def __init__(self, app: ASGIApp, limit: int) -> None:
        self.app, self.limit = app, limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = dict(scope["headers"]).get(b"content-length")
        too_large = PayloadTooLarge(f"the request body is over the limit of {self.limit} bytes", "body")
        if declared is not None and (not declared.isdigit() or int(declared) > self.limit):
            response = error_response(too_large if declared.isdigit() else
                                      InvalidInput("invalid Content-Length header", "content-length"))
            return await response(scope, receive, send)
        received = 0

        async def limited() -> dict:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.limit:
                    raise too_large
            return message

        await self.app(scope, limited, send)
