"""The README's quick-start commands, run as written against `bodyformer serve` on the repository's
own model store (the default model), with only the ports changed to free ones."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from bodyformer.motion import read_bvh

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
sys.path.insert(0, str(ROOT / "tests" / "deploy"))
from deploykit import VENV_BIN, free_port, stop, tool, wait_http  # noqa: E402


def shell_blocks(section: str) -> list[str]:
    """The ```sh blocks under the README heading `section` (## or ###), down to the next heading of
    its level or above."""
    text = README.read_text()
    found = re.search(rf"^(#{{2,3}}) {re.escape(section)}\n", text, re.M)
    assert found, f"the README has no heading {section!r}"
    end = re.compile(rf"^#{{2,{len(found.group(1))}}} ", re.M).search(text, found.end())
    return re.findall(r"```sh\n(.*?)```", text[found.end():end.start() if end else None], re.S)


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    http, grpc = free_port(), free_port()
    env = {**os.environ, "PATH": f"{VENV_BIN}:{os.environ['PATH']}"}
    proc = subprocess.Popen([str(VENV_BIN / "bodyformer"), "serve", "--host", "127.0.0.1", "--port", str(http),
                             "--grpc-host", "127.0.0.1", "--grpc-port", str(grpc)],
                            cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    status = wait_http(f"http://127.0.0.1:{http}/v2/health/ready", proc, seconds=240)
    assert status == 200, f"the default model in model_store/ did not get ready ({status})"
    yield http, grpc, env
    stop(proc)


def run_block(block: str, http: int, grpc: int, env: dict, cwd: Path) -> str:
    script = block.replace("localhost:8000", f"localhost:{http}").replace("localhost:50051", f"localhost:{grpc}")
    script = script.replace("examples/", f"{ROOT}/examples/").replace(".venv/bin/", f"{VENV_BIN}/")
    result = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=cwd, env=env,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, f"{script}\n--- stdout\n{result.stdout[-2000:]}\n--- stderr\n{result.stderr[-2000:]}"
    return result.stdout


def test_quick_start_curl_gives_a_bvh_and_json(server, tmp_path):
    http, grpc, env = server
    (curl_block,) = shell_blocks("REST")
    out = run_block(curl_block, http, grpc, env, tmp_path)
    bvh = read_bvh(tmp_path / "gesture.bvh")
    assert bvh.fps == 20 and bvh.num_frames == pytest.approx(7.38 * 20, abs=2)  # examples/speech.wav is 7.38 s
    assert '"models"' in out
    import json
    answer = json.loads((tmp_path / "gestures.json").read_text())
    assert len(answer["samples"]) == 3 and answer["has_words"]


def test_quick_start_grpcurl_and_python_client(server, tmp_path):
    http, grpc, env = server
    tool("grpcurl")  # installed by deploy/install-tools.sh
    grpcurl_block, python_block = shell_blocks("gRPC")
    listing = run_block(grpcurl_block, http, grpc, env, tmp_path)
    assert "bodyformer.v1.GestureService" in listing and '"joints"' in listing
    streamed = run_block(python_block, http, grpc, env, tmp_path)
    assert streamed.splitlines()[-1].startswith("done")
    assert "sample 1: frames" in streamed


def test_avatar_curls_give_a_glb_with_three_animations_and_a_vrma(server, tmp_path):
    import pygltflib

    http, grpc, env = server
    (block,) = shell_blocks("Avatars: GLB and VRM Animation")
    run_block(block, http, grpc, env, tmp_path)
    glb = pygltflib.GLTF2.load(str(tmp_path / "gesture.glb"))
    assert [a.name.rsplit("-", 1)[1] for a in glb.animations] == ["seed7", "seed8", "seed9"]
    vrma = pygltflib.GLTF2.load_binary(str(tmp_path / "gesture.vrma"))
    assert "leftHand" in vrma.extensions["VRMC_vrm_animation"]["humanoid"]["humanBones"]


def test_live_client_streams_the_example_in_real_time(server, tmp_path):
    http, grpc, env = server
    (block,) = shell_blocks("Live")
    lines = run_block(block, http, grpc, env, tmp_path).splitlines()
    frames = [line for line in lines if line.startswith("frame ")]
    assert len(frames) == pytest.approx(7.38 * 20, abs=2)  # every frame of examples/speech.wav came back
    # the summary; its latency is bounded by tests/service's live tests, not on a machine shared with them
    assert re.match(r"demo v\d+: \d+ frames; latency after the frame's audio was sent p50 \d+ ms", lines[-1]), lines[-1]
