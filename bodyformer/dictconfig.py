"""A mixin for frozen config dataclasses that travel as plain dicts (checkpoints, manifests)."""
from __future__ import annotations

from dataclasses import asdict, fields, replace
from typing import Self


class DictConfig:
    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, values: dict) -> Self:
        """The config from `to_dict`'s output; unknown keys are an error, not silently dropped."""
        unknown = set(values) - {f.name for f in fields(cls)}
        if unknown:
            raise ValueError(f"unknown {cls.__name__} fields: {sorted(unknown)}")
        return cls(**values)

    def with_(self, **changes) -> Self:
        return replace(self, **changes)
