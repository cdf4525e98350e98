"""Domain errors and the one table that maps each to an HTTP status and a gRPC code.

The FastAPI exception handlers and the gRPC servicer both read `STATUS`, so the two
transports cannot disagree about an error (a test checks, live, that both transports agree).
Every error a client can cause is a `ServiceError` with a 4xx status; anything else is a bug
and becomes `InternalError` (500 / INTERNAL) without its details leaking out.
"""
from __future__ import annotations

from http import HTTPStatus

import grpc


class ServiceError(Exception):
    """An error with a reason a client can act on; `field` names the request field at fault."""

    code = "internal"  # the `error` value of the JSON body

    def __init__(self, detail: str, field: str | None = None) -> None:
        super().__init__(detail)
        self.detail = detail
        self.field = field

    def body(self) -> dict[str, str]:
        body = {"error": self.code, "detail": self.detail}
        if self.field is not None:
            body["field"] = self.field
        return body


class InvalidInput(ServiceError):
    code = "invalid_input"


class Unauthorized(ServiceError):
    code = "unauthorized"


class Forbidden(ServiceError):
    code = "forbidden"


class ModelNotFound(ServiceError):
    code = "model_not_found"

    def __init__(self, name: str) -> None:
        super().__init__(f"no model named {name!r} in the model store; GET /v1/models lists them", "model")


class ModelNotReady(ServiceError):
    code = "model_not_ready"

    def __init__(self, name: str, reason: str) -> None:
        super().__init__(f"model {name!r} is not ready: {reason}", "model")


class PayloadTooLarge(ServiceError):
    code = "payload_too_large"


class TooManyRequests(ServiceError):
    code = "too_many_requests"

    def __init__(self, limit: int, retry_after: int) -> None:
        super().__init__(f"the server is already running {limit} generations; retry in {retry_after} s")
        self.retry_after = retry_after


class TooManyStreams(ServiceError):
    code = "too_many_streams"

    def __init__(self, limit: int) -> None:
        super().__init__(f"the server is already serving {limit} live streams; retry later or on another replica")


class DeadlineExceeded(ServiceError):
    code = "deadline_exceeded"


class ShuttingDown(ServiceError):
    code = "shutting_down"

    def __init__(self) -> None:
        super().__init__("the server is shutting down; retry on another replica")


class InternalError(ServiceError):
    code = "internal"


# error type -> (HTTP status, gRPC code). Subclasses of ServiceError not listed are a bug
# (test_errors.py checks every subclass is here).
STATUS: dict[type[ServiceError], tuple[HTTPStatus, grpc.StatusCode]] = {
    InvalidInput: (HTTPStatus.BAD_REQUEST, grpc.StatusCode.INVALID_ARGUMENT),
    Unauthorized: (HTTPStatus.UNAUTHORIZED, grpc.StatusCode.UNAUTHENTICATED),
    Forbidden: (HTTPStatus.FORBIDDEN, grpc.StatusCode.PERMISSION_DENIED),
    ModelNotFound: (HTTPStatus.NOT_FOUND, grpc.StatusCode.NOT_FOUND),
    ModelNotReady: (HTTPStatus.SERVICE_UNAVAILABLE, grpc.StatusCode.UNAVAILABLE),
    PayloadTooLarge: (HTTPStatus.REQUEST_ENTITY_TOO_LARGE, grpc.StatusCode.RESOURCE_EXHAUSTED),
    TooManyRequests: (HTTPStatus.TOO_MANY_REQUESTS, grpc.StatusCode.RESOURCE_EXHAUSTED),
    TooManyStreams: (HTTPStatus.TOO_MANY_REQUESTS, grpc.StatusCode.RESOURCE_EXHAUSTED),
    DeadlineExceeded: (HTTPStatus.GATEWAY_TIMEOUT, grpc.StatusCode.DEADLINE_EXCEEDED),
    ShuttingDown: (HTTPStatus.SERVICE_UNAVAILABLE, grpc.StatusCode.UNAVAILABLE),
    InternalError: (HTTPStatus.INTERNAL_SERVER_ERROR, grpc.StatusCode.INTERNAL),
}


def http_status(error: ServiceError) -> HTTPStatus:
    return STATUS[type(error)][0]


def grpc_code(error: ServiceError) -> grpc.StatusCode:
    return STATUS[type(error)][1]


def as_service_error(error: BaseException) -> ServiceError:
    """A ServiceError as is; anything else as an InternalError that hides its details."""
    if isinstance(error, ServiceError):
        return error
    return InternalError("internal error; the server log has the details (search for the request id)")
