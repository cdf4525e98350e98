"""A mixin for frozen config dataclasses that travel as plain dicts (checkpoints, manifests)."""
from __future__ import annotations

from dataclasses import asdict, fields, replace
from typing import ClassVar, Self


def without_retired(values: dict, retired: dict[str, object], what: str) -> dict:
    """`values` less the fields that have left the code, each of which may only hold the value at
    which it did nothing (`retired`: field -> that value); a file that used one is refused by name."""
    used = {k: v for k, v in values.items() if k in retired and v != retired[k]}
    if used:
        raise ValueError(f"{what} uses switches that have left the code: {used}; read it with a version of "
                         "this project from before 2026-12-24")
    return {k: v for k, v in values.items() if k not in retired}


class DictConfig:
    # fields whose trials lost and that left the code, with the value at which each did nothing: a
    # checkpoint's config may still hold them at that value
    RETIRED: ClassVar[dict[str, object]] = {}

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, values: dict) -> Self:
        """The config from `to_dict`'s output; unknown keys are an error, not silently dropped."""
        values = without_retired(values, cls.RETIRED, f"this {cls.__name__}")
        unknown = set(values) - {f.name for f in fields(cls)}
        if unknown:
            raise ValueError(f"unknown {cls.__name__} fields: {sorted(unknown)}")
        return cls(**values)

    def with_(self, **changes) -> Self:
        return replace(self, **changes)

    def with_settings(self, settings: list[str]) -> Self:
        """The config with `KEY=VALUE` settings (command-line text) applied, each value read as its
        field's type; an unknown key or a value of the wrong type is a ValueError naming it."""
        types = {f.name: type(getattr(self, f.name)) for f in fields(self)}
        changes = {}
        for setting in settings:
            key, sep, text = setting.partition("=")
            if not sep or key not in types:
                raise ValueError(f"{setting!r}: expected KEY=VALUE with KEY one of {', '.join(sorted(types))}")
            kind = types[key]
            if kind is bool:
                if text.lower() not in ("true", "false", "1", "0"):
                    raise ValueError(f"{key}={text}: expected true or false")
                changes[key] = text.lower() in ("true", "1")
            else:
                try:
                    changes[key] = kind(text)
                except ValueError:
                    raise ValueError(f"{key}={text}: expected a {kind.__name__}") from None
        return self.with_(**changes)
