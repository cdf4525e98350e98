"""Run under torchrun by test_ddp.py: trains the tiny model on synthetic windows and saves this
rank's final weights as <out>/rank<r>.pt."""
from __future__ import annotations

import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).parent))
from conftest import make_windows  # noqa: E402

from bodyformer.nn import MODEL_CONFIGS  # noqa: E402
from bodyformer.train.config import TRAIN_CONFIGS  # noqa: E402
from bodyformer.train.data import training_data  # noqa: E402
from bodyformer.train.trainer import Trainer, setup_distributed, teardown_distributed  # noqa: E402


def main(out: Path) -> None:
    torch.set_num_threads(1)
    ddp = setup_distributed("cpu")
    data = training_data(make_windows(clips=4), val_fraction=0.25, seed=0)
    model_config = MODEL_CONFIGS["tiny"].with_(pose_dim=18, window=16)
    trainer = Trainer(model_config, TRAIN_CONFIGS["tiny"].with_(epochs=1), data, out / "run", ddp)
    initial = {k: v.clone() for k, v in trainer.model.state_dict().items()}
    trainer.fit()
    torch.save({"initial": initial, "final": trainer.model.state_dict()}, out / f"rank{ddp.rank}.pt")
    teardown_distributed(ddp)


if __name__ == "__main__":
    main(Path(sys.argv[1]))
