"""FastAPI dependencies as Annotated aliases: the data plane, the request's context, the admin
check (which reads the settings), and the one conversion of validation errors to InvalidInput."""
from __future__ import annotations

import secrets
from typing import Annotated

from fastapi import Depends, Request
from pydantic import ValidationError

from service.dataplane import DataPlane
from service.errors import Forbidden, InvalidInput, Unauthorized
from service.logs import RequestContext
from service.settings import Settings


def get_dataplane(request: Request) -> DataPlane:
    return request.app.state.dataplane


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


def get_context(request: Request) -> RequestContext:
    return request.state.ctx  # set by the request middleware in service/app.py


def require_admin(request: Request) -> None:
    """Repository control needs `Authorization: Bearer <admin token>`; without a configured
    token it is disabled altogether, so an unconfigured server cannot be reloaded by anyone."""
    token = get_settings(request).admin_token
    if token is None or not token.get_secret_value():  # an empty token would match an empty header
        raise Forbidden("repository control is disabled: start the server with --admin-token "
                        "(or BODYFORMER_ADMIN_TOKEN) to enable it")
    scheme, _, given = request.headers.get("authorization", "").partition(" ")
    if scheme.lower() != "bearer" or not secrets.compare_digest(given.encode(), token.get_secret_value().encode()):
        raise Unauthorized("repository control needs the header 'Authorization: Bearer <admin token>'")


DataPlaneDep = Annotated[DataPlane, Depends(get_dataplane)]
ContextDep = Annotated[RequestContext, Depends(get_context)]
AdminDep = Depends(require_admin)


def invalid_input(errors: list[dict]) -> InvalidInput:
    """pydantic / FastAPI validation errors -> InvalidInput naming the first field at fault."""
    first = errors[0]
    location = [str(part) for part in first.get("loc", ()) if part not in ("body", "query", "path", "form")]
    field = ".".join(location) or None
    detail = "; ".join(f"{'.'.join(str(p) for p in e.get('loc', ()) if p != 'body') or 'body'}: {e.get('msg')}"
                       for e in errors)
    return InvalidInput(detail, field)


def parse_params(model: type, values: dict):
    try:
        return model.model_validate(values)
    except ValidationError as error:
        raise invalid_input(error.errors()) from None
