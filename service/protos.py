"""The gRPC stubs of proto/bodyformer/v1/gesture.proto: `gesture_pb2` and `gesture_pb2_grpc`.

They are build output (service/_generated/, git-ignored): setup.py generates them when the
package is built or installed, editable installs included, so importing them needs no
grpcio-tools and writes nothing. In a checkout, stubs older than the .proto beside them are
refused, since they would silently disagree with it.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
PROTO = _PACKAGE.parent / "proto" / "bodyformer" / "v1" / "gesture.proto"  # absent once installed
STAMP = _PACKAGE / "_generated" / "gesture.proto.sha256"  # the hash of the proto they came from
_REGENERATE = "reinstall the package to generate them: .venv/bin/pip install -e . (which `make venv` runs)"

if PROTO.exists() and STAMP.exists() and STAMP.read_text().strip() != hashlib.sha256(PROTO.read_bytes()).hexdigest():
    raise ImportError(f"the gRPC stubs in {STAMP.parent} are older than {PROTO}; {_REGENERATE}")
try:
    from service._generated import gesture_pb2, gesture_pb2_grpc
except ModuleNotFoundError as error:
    if error.name != "service._generated":
        raise
    raise ImportError(f"the gRPC stubs ({STAMP.parent}) are missing; {_REGENERATE}") from None

__all__ = ["gesture_pb2", "gesture_pb2_grpc"]
