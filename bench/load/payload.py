"""The generate request bodies the load tests send (shared by locustfile.py and run_load_test.py;
no locust import here)."""
from __future__ import annotations

import json
import statistics
import time
import urllib.request
import uuid
from pathlib import Path

CLIPS_DIR = Path(__file__).resolve().parent / "clips"
CLIPS = {  # real espeak-ng speech with exact word timings (clips/make_clips.py)
    "5s": (CLIPS_DIR / "speech_5s.wav", CLIPS_DIR / "words_5s.json"),  # 5.906 s
    "15s": (CLIPS_DIR / "speech_15s.wav", CLIPS_DIR / "words_15s.json"),  # 15.0 s
}


def multipart_body(audio: bytes, words: bytes, fields: dict[str, str]) -> tuple[bytes, str]:
    """A multipart/form-data body (audio file, words file, form fields) and its content type."""
    boundary = uuid.uuid4().hex
    parts = [
        (f'--{boundary}\r\nContent-Disposition: form-data; name="audio"; filename="speech.wav"\r\n'
         "Content-Type: audio/wav\r\n\r\n").encode() + audio + b"\r\n",
        (f'--{boundary}\r\nContent-Disposition: form-data; name="words"; filename="words.json"\r\n'
         "Content-Type: application/json\r\n\r\n").encode() + words + b"\r\n",
    ]
    parts += [f'--{boundary}\r\nContent-Disposition: form-data; name="{k}"\r\n\r\n{v}\r\n'.encode()
              for k, v in fields.items()]
    return b"".join(parts) + f"--{boundary}--\r\n".encode(), f"multipart/form-data; boundary={boundary}"


def generate_body(clip: str, samples: int, fmt: str = "json") -> tuple[bytes, str]:
    wav, words = CLIPS[clip]
    return multipart_body(wav.read_bytes(), words.read_bytes(), {"num_samples": str(samples), "seed": "7", "format": fmt})


def solo_requests(base_url: str, clip: str, samples: int, count: int, model: str = "default") -> list[float]:
    """`count` requests one after another (urllib, no locust): their latencies in ms. Raises on a non-200."""
    body, content_type = generate_body(clip, samples)
    latencies = []
    for _ in range(count):
        request = urllib.request.Request(f"{base_url}/v1/models/{model}/generate", data=body, method="POST",
                                         headers={"Content-Type": content_type})
        started = time.perf_counter()
        with urllib.request.urlopen(request, timeout=300) as response:
            answer = json.loads(response.read())
        latencies.append((time.perf_counter() - started) * 1000)
        if len(answer["samples"]) != samples:
            raise RuntimeError(f"{len(answer['samples'])} samples, not {samples}")
    return latencies


def median(values: list[float]) -> float:
    return statistics.median(values)
