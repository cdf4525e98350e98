"""GET /v1/avatars: the avatars baked into the store (model_store/avatars/NAME.glb), for `avatar_name`."""
from __future__ import annotations

from fastapi import APIRouter
from pydantic import BaseModel, Field

from service.api.deps import DataPlaneDep

router = APIRouter(prefix="/v1/avatars", tags=["avatars"])


class AvatarList(BaseModel):
    avatars: list[str] = Field(description="names a request's `avatar_name` may give")


@router.get("", response_model=AvatarList, summary="List the avatars baked into the store")
async def list_avatars(dataplane: DataPlaneDep) -> AvatarList:
    return AvatarList(avatars=dataplane.avatars.names())
