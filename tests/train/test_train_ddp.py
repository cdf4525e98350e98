"""Two gloo processes under torchrun train in lock-step: both end with the same weights."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

import torch


@pytest.mark.slow
def test_two_cpu_ranks_end_with_identical_weights(tmp_path):
    worker = Path(__file__).with_name("ddp_worker.py")
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    result = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", "2",
                             str(worker), str(tmp_path)], env=env, capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stderr[-3000:]
    ranks = [torch.load(tmp_path / f"rank{r}.pt", weights_only=True) for r in (0, 1)]
    for name, value in ranks[0]["final"].items():
        assert torch.equal(value, ranks[1]["final"][name]), name
    changed = [k for k, v in ranks[0]["final"].items() if not torch.equal(v, ranks[0]["initial"][k])]
    assert any("encoder" in k for k in changed) and any("cross_attn" in k for k in changed)
    assert (tmp_path / "run" / "last.pt").exists()
