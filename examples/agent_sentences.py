"""Drive an agent sentence by sentence over gRPC, each sentence going on from where the last ended:
`.venv/bin/python examples/agent_sentences.py AUDIO WORDS [HOST:PORT] [--sentences 3] [--style NAME]
[--out DIR]`.

A virtual-agent backend gets its speech a sentence at a time (an LLM writes a line, a TTS speaks
it). This client plays that backend with one recording: it cuts AUDIO at the gaps between the words
of WORDS (JSON `[{"word", "start", "end"}]` in seconds) into `--sentences` pieces, and asks for each
piece's gestures as soon as it is "spoken", sending the previous answer's continuation token as
`continue_from`: the hands carry on from the last frame instead of jumping back to the start pose,
and the character keeps the style its first answer drew (or `--style`, a name `GetModel` lists).
The server keeps nothing between the requests: the token holds what it needs. Each sentence's
motion is written as a BVH in `--out`; played one after another they make one motion.
"""
from __future__ import annotations

import argparse
import io
import json
from pathlib import Path

import grpc
import soundfile as sf

from service.protos import gesture_pb2, gesture_pb2_grpc  # generated from proto/bodyformer/v1/gesture.proto


def sentences(audio_path: Path, words_path: Path, count: int) -> list[tuple[bytes, list[dict]]]:
    """The recording as `count` WAV pieces cut in the word gaps nearest equal shares, with their words."""
    audio, rate = sf.read(audio_path, dtype="float32")
    words = json.loads(words_path.read_text())
    words = words["words"] if isinstance(words, dict) else words
    gaps = [(a["end"] + b["start"]) / 2 for a, b in zip(words, words[1:])]
    end = len(audio) / rate
    cuts = [0.0] + [min(gaps, key=lambda g: abs(g - end * k / count)) for k in range(1, count)] + [end]
    pieces = []
    for start, stop in zip(cuts, cuts[1:]):
        buffer = io.BytesIO()
        sf.write(buffer, audio[int(start * rate):int(stop * rate)], rate, format="WAV")
        inside = [{"word": w["word"], "start": w["start"] - start, "end": w["end"] - start}
                  for w in words if start <= w["start"] < stop]
        pieces.append((buffer.getvalue(), inside))
    return pieces


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("audio", type=Path)
    parser.add_argument("words", type=Path)
    parser.add_argument("target", nargs="?", default="localhost:50051")
    parser.add_argument("--sentences", type=int, default=3)
    parser.add_argument("--style", default="", help="a style the model lists (GetModel's styles); default: its draw")
    parser.add_argument("--out", type=Path, default=Path("agent-sentences"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    token = ""
    with grpc.insecure_channel(args.target) as channel:
        stub = gesture_pb2_grpc.GestureServiceStub(channel)
        for k, (wav, words) in enumerate(sentences(args.audio, args.words, args.sentences)):
            answer = stub.Generate(gesture_pb2.GenerateRequest(
                model="default", audio=wav, words=[gesture_pb2.Word(**w) for w in words], seed=k,
                continue_from=token, style=args.style, format="bvh"), timeout=60)
            sample = answer.samples[0]  # a file answer's samples: seed, style and continuation, no frames
            token = sample.continuation  # the next sentence goes on from here
            path = args.out / f"sentence-{k}.bvh"
            path.write_bytes(answer.file)
            print(f"{path}: style {sample.style or '(the model names none)'}, next token {len(token)} characters")

if __name__ == "__main__":
    main()
