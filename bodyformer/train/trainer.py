"""The training loop: phase 1 (intra-modal pre-training), then phase 2 (cross-modal), on CPU or CUDA,
in one process or under torchrun (DistributedDataParallel; gloo on CPU, NCCL on CUDA)."""
from __future__ import annotations

import math
import os
import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
import torch
import torch.distributed as dist
import torch.nn as nn
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader, DistributedSampler
from tqdm import tqdm

from bodyformer.constants import N_MELS
from bodyformer.data.lexicon import GESTURE_CLASSES
from bodyformer.speech.gesture_tags import GESTURE_TAGS_FILE, GestureTags
from bodyformer.nn import BodyFormer, BodyFormerConfig
from bodyformer.train.checkpoint import load_checkpoint, save_checkpoint
from bodyformer.train.config import TrainConfig
from bodyformer.train.data import TrainingData, WindowDataset, stats_to_tensors
from bodyformer.train.losses import (joint_variance_weights, kl_weight, motion_dropout, scheduled_sampling_share,
                                     warmup_cosine)
from bodyformer.runtime.prior import Prior, mixture_prior
from bodyformer.train.objectives import (CrossModalObjective, PretrainObjective, free_running_terms,
                                         validation_terms, window_posteriors)
from bodyformer.train.runlog import RunLog

PRETRAIN, CROSSMODAL = "pretrain", "crossmodal"
AGGREGATE_WINDOWS = 512  # training windows the aggregate posterior is fitted on


def _copy(weights: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    return {name: value.detach().clone() for name, value in weights.items()}


def _tensor(array: np.ndarray) -> torch.Tensor:
    return torch.as_tensor(np.asarray(array, np.float32))


class CheckpointScoring(Protocol):
    """Scores a free-running epoch's servable checkpoint state (with its sampling prior, as best.pt holds
    it); returns figures for the epoch's log, among them `choice_score` (lower is better), on which the
    run then chooses best.pt. `bodyformer train` hands in evaluate.checkpoint_figures over whole
    validation recordings (TrainConfig.free_run_figures): training itself imports no evaluation."""

    def __call__(self, state: dict) -> dict[str, float]: ...


@dataclass(frozen=True)
class Distributed:
    rank: int = 0
    world_size: int = 1
    device: torch.device = torch.device("cpu")

    @property
    def is_main(self) -> bool:
        return self.rank == 0


def setup_distributed(device: str) -> Distributed:
    """One process, or the process group torchrun describes in its environment variables."""
    world_size = int(os.environ.get("WORLD_SIZE", "1"))
    if world_size == 1:
        return Distributed(device=torch.device(device))
    local_rank = int(os.environ.get("LOCAL_RANK", "0"))
    if device == "cuda":
        torch.cuda.set_device(local_rank)
    dist.init_process_group("nccl" if device == "cuda" else "gloo")
    where = torch.device(f"cuda:{local_rank}") if device == "cuda" else torch.device("cpu")
    return Distributed(rank=dist.get_rank(), world_size=world_size, device=where)


def teardown_distributed(ddp: Distributed) -> None:
    if ddp.world_size > 1:
        dist.destroy_process_group()


def build_optimizer(module: nn.Module, lr: float, config: TrainConfig) -> torch.optim.AdamW:
    """AdamW with weight decay on Linear weights only: not on biases, LayerNorms, the learnable
    frequencies, the start pose, the prior or the PMA seed."""
    decay = {id(m.weight) for m in module.modules() if isinstance(m, nn.Linear)}
    params = [p for p in module.parameters() if p.requires_grad]
    groups = [{"params": [p for p in params if id(p) in decay], "weight_decay": config.weight_decay},
              {"params": [p for p in params if id(p) not in decay], "weight_decay": 0.0}]
    return torch.optim.AdamW(groups, lr=lr, betas=(config.beta1, config.beta2))


class Trainer:
    def __init__(self, model_config: BodyFormerConfig, config: TrainConfig, data: TrainingData, run_dir: Path,
                 ddp: Distributed = Distributed(), scoring: CheckpointScoring | None = None):
        """`scoring`: scores each free-running epoch's checkpoint (config.free_run_figures); None: the run
        chooses on the free-running metric (config.free_run_every) or the teacher-forced one."""
        self.model_config = model_config
        self.config = config
        self.data = data
        self.run_dir = Path(run_dir)
        self.ddp = ddp
        self.scoring = scoring
        self.device = ddp.device
        torch.manual_seed(config.seed)  # the same initial weights on every rank
        self.model = BodyFormer(model_config).to(self.device)
        for dataset in (data.train, data.val):
            dataset.draw_partners = config.style_dims > 0
        if config.varied_audio > 0:
            if data.train.audio_variants is None or not len(data.train.audio_variants):
                raise ValueError("varied_audio needs windows made with audio_variants > 0")
            data.train.varied_audio = config.varied_audio  # validation hears the corpus as recorded
        if config.mirrored > 0:
            if data.train.mirror is None:
                raise ValueError("mirrored needs the skeleton's mirror (<run>/mirror.npz, made with the windows "
                                 "of a corpus whose skeleton is left-right symmetric)")
            data.train.mirrored = config.mirrored  # validation sees the capture as recorded
        self.log = RunLog(self.run_dir, enabled=ddp.is_main)
        if ddp.is_main:
            self.run_dir.mkdir(parents=True, exist_ok=True)
        self.best_val = math.inf
        self.best_epoch = -1
        self.motion_std = torch.as_tensor(np.asarray(data.stats.motion_std), dtype=torch.float32).to(self.device)
        self.joint_weights = joint_variance_weights(self.motion_std) if config.joint_weighting == "variance" else None
        # the normalised value of the zero word vector a request without word timings gets
        words_mean, words_std = np.asarray(data.stats.speech_mean)[N_MELS:], np.asarray(data.stats.speech_std)[N_MELS:]
        self.no_words = torch.as_tensor(-words_mean / words_std, dtype=torch.float32).to(self.device)
        self.mel_stats = tuple(torch.as_tensor(np.asarray(values)[:N_MELS], dtype=torch.float32).to(self.device)
                               for values in (data.stats.speech_mean, data.stats.speech_std))
        self.tag_vectors = self._tag_vectors(words_mean, words_std) if config.tagged_words > 0 else None
        arms = [j for j, name in enumerate(data.joint_names) if "Arm" in name or "Hand" in name]
        self.arm_joints = arms or list(range(len(data.joint_names)))

    def _tag_vectors(self, words_mean: np.ndarray, words_std: np.ndarray) -> torch.Tensor:
        """[len(GESTURE_CLASSES), 32]: each class's gesture tag vector from <run>/gesture_tags.npz (made
        with the windows), normalised as the word columns are; zero for a class the corpus lacks."""
        path = self.run_dir / GESTURE_TAGS_FILE
        if not path.exists():
            raise FileNotFoundError(f"tagged_words needs {path}, made with the windows from a corpus with "
                                    "gesture labels")
        tags = GestureTags.load(path)
        vectors = np.stack([(tags.vector(name) - words_mean) / words_std if name in tags.classes
                            else np.zeros_like(words_mean) for name in GESTURE_CLASSES])
        return torch.as_tensor(vectors, dtype=torch.float32).to(self.device)

    # --- the plan -----------------------------------------------------------------------------------

    def fit(self, resume: bool = False) -> dict:
        """Run both phases (or what remains of them after `resume`); returns the last epoch's numbers."""
        phases = ([(PRETRAIN, self.config.epochs_pretrain)] if self.config.pretrain else []) + \
                 [(CROSSMODAL, self.config.epochs)]
        state = None
        last = self.run_dir / "last.pt"
        if resume and last.exists():
            state = load_checkpoint(last, self.device)
            self.model.load_state_dict(state["model"])
            self.best_val, self.best_epoch = state["best_val"], state["best_epoch"]
            names = [name for name, _ in phases]
            phases = phases[names.index(state["phase"]):] if state["phase"] in names else phases
        summary: dict = {}
        for name, epochs in phases:
            resumed = state if state is not None and state["phase"] == name else None
            summary = self._run_phase(name, epochs, resumed)
        return summary

    def _loader(self, dataset: WindowDataset, shuffle: bool) -> DataLoader:
        # a DistributedSampler with explicit rank works without a process group, so one code path
        sampler = DistributedSampler(dataset, num_replicas=self.ddp.world_size, rank=self.ddp.rank,
                                     shuffle=shuffle, seed=self.config.seed, drop_last=False)
        return DataLoader(dataset, batch_size=self.config.batch_size, sampler=sampler)

    def _run_phase(self, phase: str, epochs: int, state: dict | None) -> dict:
        c = self.config
        objective = (PretrainObjective(self.model, c) if phase == PRETRAIN
                     else CrossModalObjective(self.model, c, self.joint_weights, self.no_words, self.mel_stats,
                                              self.tag_vectors))
        objective.to(self.device)
        loader = self._loader(self.data.train, shuffle=True)
        total_steps = max(epochs * len(loader), 1)
        warmup = int((c.warmup_fraction_pretrain if phase == PRETRAIN else c.warmup_fraction) * total_steps)
        optimizer = build_optimizer(objective, c.lr_pretrain if phase == PRETRAIN else c.lr, c)
        scheduler = torch.optim.lr_scheduler.LambdaLR(
            optimizer, lambda s: warmup_cosine(s, warmup, total_steps, c.min_lr_fraction))
        start_epoch, step = 0, 0
        if state is not None:
            optimizer.load_state_dict(state["optimizer"])
            scheduler.load_state_dict(state["scheduler"])
            if phase == PRETRAIN:
                objective.speech_head.load_state_dict(state["pretrain_head"])
            start_epoch, step = state["epoch"], state["step"]
        # phase 1 leaves cross-attention, posterior and prior unused
        wrapped = (DistributedDataParallel(objective, find_unused_parameters=phase == PRETRAIN)
                   if self.ddp.world_size > 1 else objective)
        summary: dict = {}
        for epoch in range(start_epoch, epochs):
            # seeded per (phase, epoch, rank): a resumed run draws the same masks as an unbroken one
            torch.manual_seed(c.seed + 1_000_003 * (phase == CROSSMODAL) + 1009 * epoch + self.ddp.rank)
            loader.sampler.set_epoch(epoch)
            started = time.perf_counter()
            train, step, frames = self._train_epoch(phase, wrapped, optimizer, scheduler, loader, epoch, epochs,
                                                    step, int(c.motion_dropout_fraction * total_steps))
            seconds = time.perf_counter() - started
            val = self._validate(phase, objective)
            servable = None  # a free-running epoch's checkpoint as it would be served, kept whole
            if phase == CROSSMODAL and self._free_runs(epoch, epochs):
                aggregate = self._aggregate_posterior() if c.prior_fit == "aggregate" else None
                servable = self._with_sampling_prior(self._model_state(phase, epoch + 1, step), aggregate)
                val |= self._validate_free_running(self._sampling_prior(aggregate))
                # teacher-forced fit plus how far the free-running speed is from the capture's: the
                # teacher-forced metric alone could not rank two seeds whose FGD differed by 60
                val["free_metric"] = val["metric"] + val["free_speed_error"]
                if self.scoring is not None:
                    val |= self.scoring(servable)
            self.log.epoch(phase=phase, epoch=epoch + 1, split="train", step=step, lr=scheduler.get_last_lr()[0],
                           frames_per_second=frames * self.ddp.world_size / seconds, seconds=seconds, **train)
            if val:
                self.log.epoch(phase=phase, epoch=epoch + 1, split="val", step=step, **val)
            key = "choice_score" if self.scoring is not None else "free_metric" if c.free_run_every else "metric"
            score = val.get(key, math.inf if c.free_run_every else train["loss"])
            improved = phase == CROSSMODAL and score < self.best_val
            if improved:
                self.best_val, self.best_epoch = score, epoch + 1
            if servable is not None:
                servable |= {"best_val": self.best_val, "best_epoch": self.best_epoch}
            if self.ddp.is_main:
                head = objective.speech_head.state_dict() if phase == PRETRAIN else None
                state_now = self._model_state(phase, epoch + 1, step, head)
                resumable = {"optimizer": optimizer.state_dict(), "scheduler": scheduler.state_dict()}
                save_checkpoint(self.run_dir / "last.pt", state_now | resumable)
                if improved:
                    save_checkpoint(self.run_dir / "best.pt", servable or self._with_sampling_prior(state_now, None))
                if servable is not None:
                    # every free-running epoch is kept, so the run's checkpoint can be chosen again
                    # on other measures (`bodyformer evaluate --checkpoints`)
                    save_checkpoint(self.run_dir / f"epoch-{epoch + 1:03d}.pt", servable)
            summary = {"phase": phase, "epoch": epoch + 1, "step": step, "train": train, "val": val,
                       "best_val": self.best_val, "frames_per_second": frames * self.ddp.world_size / seconds}
        return summary

    # --- the prior that serving samples from, and free-running validation ----------------------------

    def _free_runs(self, epoch: int, epochs: int) -> bool:
        every = self.config.free_run_every
        return bool(every) and self.ddp.is_main and len(self.data.val) > 0 and \
            ((epoch + 1) % every == 0 or epoch + 1 == epochs)

    def _aggregate_posterior(self) -> Prior:
        """The mixture of the posteriors of up to AGGREGATE_WINDOWS training windows spread evenly
        over the training set (every recording, not the first few), with its moment-matched
        Gaussian: the prior export serves (runtime.prior.mixture_prior)."""
        self.model.eval()
        chosen = np.unique(np.linspace(0, len(self.data.train) - 1, AGGREGATE_WINDOWS).round().astype(int))
        windows = [self.data.train[int(i)] for i in chosen]
        batches = [{k: torch.stack([w[k] for w in windows[i:i + 64]]).to(self.device) for k in windows[0]}
                   for i in range(0, len(windows), 64)]
        mu, logvar = window_posteriors(self.model, batches, self.config)
        return mixture_prior(mu.cpu().numpy(), logvar.cpu().numpy())

    def _sampling_prior(self, aggregate: Prior | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """(mu, logvar) that served samples will draw eta from (TrainConfig.prior_fit); `aggregate`:
        the aggregate posterior where this epoch has fitted it already."""
        if self.config.prior_fit == "learned":
            return self.model.prior.mu.detach().clone(), self.model.prior.logvar.detach().clone()
        aggregate = aggregate if aggregate is not None else self._aggregate_posterior()
        return _tensor(aggregate.mu).to(self.device), _tensor(2 * np.log(aggregate.std)).to(self.device)

    def _validate_free_running(self, prior: tuple[torch.Tensor, torch.Tensor]) -> dict[str, float]:
        self.model.eval()
        count = min(len(self.data.val), self.config.free_run_windows)
        windows = [self.data.val[i] for i in range(count)]
        batch = {k: torch.stack([w[k] for w in windows]).to(self.device) for k in windows[0]}
        terms = free_running_terms(self.model, batch, prior, self.motion_std, self.arm_joints, self.config.seed)
        self.model.train()
        return terms

    def _with_sampling_prior(self, state: dict, aggregate: Prior | None) -> dict:
        """The checkpoint to export: with prior_fit "aggregate", its prior is the Gaussian fitted to
        the aggregate posterior (the learned one kept as `learned_prior`), so export and serving need
        no change; the window posteriors themselves go in as `posterior_mixture`, for an export that
        samples the aggregate posterior as the mixture it is (`export --prior mixture`). `aggregate`:
        fitted this epoch already, or None."""
        if self.config.prior_fit != "aggregate":
            return state
        aggregate = aggregate if aggregate is not None else self._aggregate_posterior()
        weights = dict(state["model"])
        learned = {"mu": weights["prior.mu"], "logvar": weights["prior.logvar"]}
        weights["prior.mu"], weights["prior.logvar"] = _tensor(aggregate.mu), _tensor(2 * np.log(aggregate.std))
        mixture = {"mu": _tensor(aggregate.component_mu), "logvar": _tensor(2 * np.log(aggregate.component_std))}
        return state | {"model": weights, "learned_prior": learned, "prior_fit": "aggregate",
                        "posterior_mixture": mixture}

    # --- one epoch ----------------------------------------------------------------------------------

    def _train_epoch(self, phase, wrapped, optimizer, scheduler, loader, epoch, epochs, step, anneal_steps):
        c = self.config
        self.model.train()
        sums: dict[str, float] = defaultdict(float)
        frames, batches = 0, 0
        bar = tqdm(loader, desc=f"{phase} {epoch + 1}/{epochs}", disable=not self.ddp.is_main, leave=False,
                   dynamic_ncols=True)
        for i, batch in enumerate(bar):
            batch = {k: v.to(self.device, non_blocking=True) for k, v in batch.items()}
            extra = {}
            if phase == CROSSMODAL:
                extra = {"kl_weight": kl_weight(epoch + i / len(loader), c.kl_min, c.kl_max, c.kl_cycle_epochs),
                         "motion_dropout": motion_dropout(step, anneal_steps, c.motion_dropout_start,
                                                          c.motion_dropout_end),
                         "sampled_share": scheduled_sampling_share(step, anneal_steps, c.scheduled_sampling)}
            terms = wrapped(batch, **extra)
            optimizer.zero_grad(set_to_none=True)
            terms["loss"].backward()
            torch.nn.utils.clip_grad_norm_(self.model.parameters(), c.grad_clip)
            optimizer.step()
            scheduler.step()
            step += 1
            batches += 1
            frames += batch["speech"].shape[0] * batch["speech"].shape[1]
            values = {k: float(v.detach()) for k, v in terms.items()} | extra
            for k, v in values.items():
                sums[k] += v
            bar.set_postfix(loss=f"{values['loss']:.4f}")
            if step % c.log_every == 0:
                self.log.record(kind="step", phase=phase, epoch=epoch + 1, step=step,
                                lr=scheduler.get_last_lr()[0], **values)
        return {k: v / max(batches, 1) for k, v in sums.items()}, step, frames

    @torch.no_grad()
    def _validate(self, phase: str, objective: nn.Module) -> dict[str, float]:
        """Mean loss terms over the validation windows, each rank taking a shard and summing."""
        if len(self.data.val) == 0:
            return {}
        self.model.eval()
        objective.eval()
        sums: dict[str, torch.Tensor] = {}
        count = torch.zeros((), device=self.device)
        with torch.random.fork_rng(devices=[self.device] if self.device.type == "cuda" else []):
            torch.manual_seed(self.config.seed)  # the same masks every epoch: comparable numbers
            for batch in self._loader(self.data.val, shuffle=False):
                batch = {k: v.to(self.device) for k, v in batch.items()}
                B = batch["speech"].shape[0]
                terms = (objective(batch) if phase == PRETRAIN
                         else validation_terms(self.model, batch, self.config, self.joint_weights))
                for k, v in terms.items():
                    sums[k] = sums.get(k, torch.zeros((), device=self.device)) + v.detach() * B
                count += B
        if self.ddp.world_size > 1:
            for v in [*sums.values(), count]:
                dist.all_reduce(v)
        objective.train()
        return {k: float(v / count) for k, v in sums.items()}

    def _model_state(self, phase: str, epoch: int, step: int, pretrain_head: dict | None = None) -> dict:
        """The checkpoint without the optimiser's state: the model, its configs, statistics and skeleton."""
        stats = stats_to_tensors(self.data.stats)
        return {"model_config": self.model_config.to_dict(), "train_config": self.config.to_dict(),
                "model": _copy(self.model.state_dict()), "pretrain_head": pretrain_head,
                "phase": phase, "epoch": epoch, "step": step,
                "best_val": self.best_val, "best_epoch": self.best_epoch,
                "normalisation": stats, "joint_names": list(self.data.joint_names),
                "parents": [int(p) for p in self.data.parents], "fps": int(self.data.fps)}
