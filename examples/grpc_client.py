"""Stream gestures over gRPC: `.venv/bin/python examples/grpc_client.py AUDIO WORDS [HOST:PORT]`.

WORDS is word timings in any format the service reads (a speech engine's output as it wrote it),
sent as they are in `words_data`. Prints the stream's header (with the format the server read and
what it repaired), then one line per chunk of frames as the server decodes them.
"""
from __future__ import annotations

import sys

import grpc

from service.protos import gesture_pb2, gesture_pb2_grpc  # generated from proto/bodyformer/v1/gesture.proto


def main(audio_path: str, words_path: str, target: str = "localhost:50051") -> None:
    request = gesture_pb2.GenerateRequest(model="default", audio=open(audio_path, "rb").read(),
                                          words_data=open(words_path, "rb").read(), num_samples=2, seed=7)
    with grpc.insecure_channel(target) as channel:
        stub = gesture_pb2_grpc.GestureServiceStub(channel)
        for message in stub.GenerateStream(request, timeout=60):
            kind = message.WhichOneof("event")
            if kind == "header":
                print(f"{message.header.model} v{message.header.version}: {len(message.header.joints)} joints, "
                      f"{message.header.total_frames} frames at {message.header.fps:g} fps; word timings read as "
                      f"{message.header.words_format}")
                for warning in message.header.warnings:
                    print(f"  repaired: {warning}")
            elif kind == "chunk":
                frames = message.chunk.frames
                print(f"sample {message.chunk.sample}: frames {frames[0].index}-{frames[-1].index} "
                      f"({frames[0].time:.2f}-{frames[-1].time:.2f} s)")
            else:
                status = message.status
                print(f"done: code {status.code}, {status.frames} frames in {status.compute_seconds:.2f} s")


if __name__ == "__main__":
    main(*sys.argv[1:])
