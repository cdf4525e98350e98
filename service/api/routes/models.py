"""GET /v1/models, GET /v1/models/{model}: what the registry holds, and each model's metadata."""
from __future__ import annotations

from fastapi import APIRouter

from service.api.deps import DataPlaneDep
from service.api.schemas import ErrorBody, ModelList, ModelOut, model_out

router = APIRouter(prefix="/v1/models", tags=["models"])


@router.get("", response_model=ModelList, summary="List the models in the registry")
async def list_models(dataplane: DataPlaneDep) -> ModelList:
    return ModelList(models=[model_out(m) for m in dataplane.list_models()])


@router.get("/{model}", response_model=ModelOut, responses={400: {"model": ErrorBody}, 404: {"model": ErrorBody}},
            summary="One model's joints, fps, versions and limits")
async def get_model(model: str, dataplane: DataPlaneDep) -> ModelOut:
    """`model` is a name, `name@version` or `default`."""
    return model_out(dataplane.model_info(model))
