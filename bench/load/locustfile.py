"""Locust scenario: POST /v1/models/{model}/generate, multipart, real espeak-ng speech + words.

Each user sends requests back to back (no wait): with U users the server has U generations in
flight, so U <= max_concurrent_generations is a sustained closed-loop load that must see no
error, and U = 2x that is an overload where the only failure allowed is 429.

Configured by environment (run_load_test.py sets these):
  LOAD_CLIP      5s | 15s              (bench/load/clips/speech_5s.wav, 5.9 s; clips/speech_15s.wav)
  LOAD_SAMPLES   num_samples, e.g. 1 or 4
  LOAD_MODEL     model name (default: "default")
  LOAD_FORMAT    json | bvh (default json)
  LOAD_OVERLOAD  1: a 429 with Retry-After is an expected rejection (recorded as its own entry
                 "<name> 429"), anything else but 200 is a failure; 0: only 200 passes
  LOAD_USER_RPS  > 0: each user paces itself to at most this many requests a second
                 (locust's constant_throughput); 0 (default): back to back

  locust -f bench/load/locustfile.py --headless -u 2 -r 2 -t 20s --host http://127.0.0.1:8000
"""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

from locust import FastHttpUser, constant, constant_throughput, task

sys.path.insert(0, str(Path(__file__).resolve().parent))
from payload import generate_body  # noqa: E402

CLIP = os.environ.get("LOAD_CLIP", "5s")
SAMPLES = int(os.environ.get("LOAD_SAMPLES", "1"))
MODEL = os.environ.get("LOAD_MODEL", "default")
FORMAT = os.environ.get("LOAD_FORMAT", "json")
OVERLOAD = os.environ.get("LOAD_OVERLOAD", "0") == "1"
USER_RPS = float(os.environ.get("LOAD_USER_RPS", "0"))
NAME = f"generate {CLIP} N={SAMPLES}"
BODY, CONTENT_TYPE = generate_body(CLIP, SAMPLES, FORMAT)


class GenerateUser(FastHttpUser):
    network_timeout = 180.0
    connection_timeout = 10.0
    wait_time = constant_throughput(USER_RPS) if USER_RPS > 0 else constant(0)

    @task
    def generate(self) -> None:
        with self.client.post(f"/v1/models/{MODEL}/generate", data=BODY, headers={"Content-Type": CONTENT_TYPE},
                              name=NAME, catch_response=True) as response:
            if response.status_code == 200:
                if FORMAT == "json":
                    samples = json.loads(response.content)["samples"]
                    if len(samples) != SAMPLES:
                        response.failure(f"{len(samples)} samples, not {SAMPLES}")
                        return
                response.success()
            elif OVERLOAD and response.status_code == 429 and response.headers.get("Retry-After"):
                response.request_meta["name"] = f"{NAME} 429"  # its own row: a rejection, not a failure
                response.success()
            else:
                response.failure(f"HTTP {response.status_code}: {(response.text or '')[:200]}")
