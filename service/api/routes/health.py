"""Open Inference Protocol health: server liveness and readiness, and one model's readiness.

Not ready answers 503 (with the reason), so load balancers and Kubernetes probes can use them.
"""
from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from service.api.deps import DataPlaneDep
from service.api.schemas import ErrorBody, Live, ModelReady, Ready

router = APIRouter(tags=["health"])
_NOT_READY = {503: {"description": "not ready; the body says why"}}


@router.get("/v2/health/live", response_model=Live)
async def live(dataplane: DataPlaneDep) -> Live:
    return Live(live=dataplane.is_alive())


@router.get("/v2/health/ready", response_model=Ready, responses=_NOT_READY)
async def ready(dataplane: DataPlaneDep):
    is_ready, reason = dataplane.ready()
    body = Ready(ready=is_ready, reason=reason)
    return body if is_ready else JSONResponse(body.model_dump(), status_code=503)


@router.get("/v2/models/{model}/ready", response_model=ModelReady,
            responses={**_NOT_READY, 400: {"model": ErrorBody}, 404: {"model": ErrorBody}})
async def model_ready(model: str, dataplane: DataPlaneDep):
    is_ready, reason = dataplane.model_ready(model)
    body = ModelReady(name=model, ready=is_ready, reason=reason)
    return body if is_ready else JSONResponse(body.model_dump(), status_code=503)
