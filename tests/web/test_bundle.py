"""The committed page bundle (service/static/) is what web/src builds to, byte for byte, as the
committed Helm manifests are what the chart renders (tests/deploy/test_helm.py)."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from toolcheck import tool_unavailable

ROOT = Path(__file__).resolve().parents[2]
WEB = ROOT / "web"
STATIC = ROOT / "service" / "static"


def test_committed_bundle_is_a_fresh_build(tmp_path):
    node = shutil.which("node")
    if node is None or not (WEB / "node_modules" / "esbuild").is_dir():
        tool_unavailable("the page's build needs Node.js and web/node_modules: make web-deps")
    out = tmp_path / "static"
    result = subprocess.run([node, str(WEB / "build.mjs"), str(out)], cwd=WEB, capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    built = sorted(p.name for p in out.iterdir())
    assert built == sorted(p.name for p in STATIC.iterdir()), "service/static/ holds other files than a build"
    stale = [name for name in built if (out / name).read_bytes() != (STATIC / name).read_bytes()]
    assert not stale, f"service/static/{', '.join(stale)} stale against web/src: run `cd web && npm run build`"
