"""Repository control (Open Inference Protocol extension): rescan, load, unload. Admin token only."""
from __future__ import annotations

from fastapi import APIRouter

from service.api.deps import AdminDep, DataPlaneDep
from service.api.schemas import ErrorBody, ModelList, ModelOut, model_out

router = APIRouter(prefix="/v2/repository", tags=["repository"], dependencies=[AdminDep],
                   responses={401: {"model": ErrorBody}, 403: {"model": ErrorBody}})


@router.post("/index", response_model=ModelList, summary="Rescan the model store")
async def index(dataplane: DataPlaneDep) -> ModelList:
    return ModelList(models=[model_out(m) for m in await dataplane.index()])


@router.post("/models/{name}/load", response_model=ModelOut, responses={400: {"model": ErrorBody}, 404: {"model": ErrorBody}},
             summary="Load every version of a model not yet loaded (new versions included)")
async def load(name: str, dataplane: DataPlaneDep) -> ModelOut:
    return model_out(await dataplane.load(name))


@router.post("/models/{name}/unload", response_model=ModelOut, responses={400: {"model": ErrorBody}, 404: {"model": ErrorBody}},
             summary="Unload a model; requests in flight finish first")
async def unload(name: str, dataplane: DataPlaneDep) -> ModelOut:
    return model_out(await dataplane.unload(name))
