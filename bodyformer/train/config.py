"""Training hyper-parameters (sec. 3.4-3.5 and 4.1 of the paper) and the shipped schedules."""
from __future__ import annotations

from dataclasses import dataclass

from bodyformer.data.windows import WORD_PCA_FITS
from bodyformer.dictconfig import DictConfig
from bodyformer.constants import DEFAULT_FRONT_END, FRONT_ENDS

# the options that take one of a few names, and those names
CHOICES = {"kl_units": ("latent", "elements"), "prior_fit": ("learned", "aggregate"),
           "joint_weighting": ("channel", "variance"), "word_pca_fit": WORD_PCA_FITS,
           "speech_front_end": FRONT_ENDS}


@dataclass(frozen=True)
class TrainConfig(DictConfig):
    batch_size: int = 16
    epochs_pretrain: int = 8  # phase 1, intra-modal pre-training (paper: 50)
    epochs: int = 40  # phase 2, cross-modal learning (paper: 1500)
    lr_pretrain: float = 3e-4  # paper 1e-4 / 1e-5 for 50 / 1500 epochs; ours are far shorter
    lr: float = 2e-4
    weight_decay: float = 1e-2
    beta1: float = 0.9
    beta2: float = 0.999
    warmup_fraction_pretrain: float = 0.1  # of the phase's steps, then cosine decay
    warmup_fraction: float = 0.25  # paper: 400 warmup epochs of 1500
    min_lr_fraction: float = 0.1  # the cosine ends at lr * this
    grad_clip: float = 1.0
    # phase 1: 20% of frames changed, 10% of those to N(0,1) noise and the rest to zero
    mask_ratio: float = 0.2
    mask_noise_ratio: float = 0.1
    # phase 2 loss: MSE + magnitude_weight * L_m + lambda3 * KL, lambda3 cycling kl_min -> kl_max
    magnitude_weight: float = 0.3
    kl_min: float = 0.2
    kl_max: float = 3.0
    kl_cycle_epochs: int = 10
    # what the KL is divided by before lambda3 weighs it: "latent" (its size: demo v3 and earlier,
    # an effective beta of ~30 to 440 that collapsed the posterior) or "elements" (the window's
    # T x 6J target numbers, which puts it in ELBO units beside the per-element MSE)
    kl_units: str = "latent"
    free_bits: float = 0.0  # nats per window below which the batch-mean KL is not pushed down
    # where served samples draw eta from: "learned" (the prior's own parameters) or "aggregate" (a
    # diagonal Gaussian moment-matched to the posteriors of the training windows, written into the
    # checkpoint's prior), so that sampling covers what the posterior learned to encode
    prior_fit: str = "learned"
    # this share of training windows decodes with another window's posterior draw (detached), as served
    # samples draw eta independently of the motion they make: the decoder must then find the gesture
    # in the words, and learns to make sense of a latent that does not match them (at 0.5 on demo v6's
    # recipe the motion went still and the gestures vague: docs/lab/training-trials.md)
    latent_swap: float = 0.0
    # the last style_dims of eta come from the posterior of a partner window of the same recording
    # (train.data.recording_partners: one not overlapping it where the recording allows), the rest
    # from the window's own: those dimensions can carry only what the recording keeps throughout (its
    # style, its posture), so a served sample can vary them without contradicting the words
    style_dims: int = 0
    # with style_dims, the window's own posterior sees its motion less the window's mean pose, so the
    # posture a served sample takes can come from the style half alone (drawn from the recordings'
    # styles), not from the half that must follow the words (train.objectives.own_motion); on demo v9's
    # recipe the samples differed more but half or more of the one-handed triggers got no gesture (docs/lab/training-trials.md)
    posture_in_style: bool = False
    # scheduled sampling (Mihaylova and Martins 2019): this share of the decoder's pose inputs, ramped
    # up with the dropout annealing, comes from the model's own output of an earlier no-grad pass;
    # each further pass feeds the previous pass's output (a deeper rollout)
    scheduled_sampling: float = 0.0
    scheduled_sampling_passes: int = 1
    # this many windows of each batch take those inputs from a free-running rollout instead (no
    # gradient, the decoder one frame at a time on its own outputs, as served): what the decoder meets
    # after seconds on its own (a hand it failed to lower), which the passes, each frame one or two
    # steps from the truth, never show it. Costs about 0.7 s a step on one thread for 2 windows
    rollout_windows: int = 0
    # this share of training windows loses its word vectors (as a request without word timings
    # arrives), so the voice alone must move the body
    word_dropout: float = 0.0
    # in this share of training windows the first word of each labelled trigger phrase hears its class's
    # gesture tag vector instead of its own (speech.gesture_tags: what a word tagged `gesture: CLASS` gets),
    # so a tag asks for its gesture whatever the phrasing
    tagged_words: float = 0.0
    # this share of training windows, their style partners with them, is mirrored left for right
    # (motion.mirror, <run>/mirror.npz): the same speech with the other hand, so which hand gestures
    # is the latent's to choose, as it is a speaker's
    mirrored: float = 0.0
    # this share of training windows has its log-mel varied as another recording would (gain, tilt,
    # telephone band limit, noise floor: train.data.vary_recording), so real voices are in distribution
    vary_recording: float = 0.0
    # what the model hears of the log-mel (speech.front_end): "log-mel" as computed, or "level-normalised",
    # the recording's level and noise floor taken out causally, so real voices at any gain or over a
    # noise floor sound as the corpus does
    speech_front_end: str = DEFAULT_FRONT_END
    # the windows are made with this many variants of each recording's waveform (microphone, room, noise
    # floor, level, telephone band or codec: data.recording_variants), and this share of training windows
    # hears its audio through one of them, drawn afresh each time
    audio_variants: int = 0
    varied_audio: float = 0.0
    # this share of training windows has the encoder's right context cut, as a live stream's lookahead
    # cuts it: no pose hears speech further than a lookahead drawn from 0.25 to 1 s past it
    # (train.objectives.live_right_context)
    right_context_cut: float = 0.0
    # this share of training batches is cut to a random length from `short_window_frames` to the whole
    # window, each window at its own offset (train.data.shorten_windows): a live stream's windows are
    # shorter than offline ones, so that the encoder's cost a chunk stays bounded, and a window that
    # begins mid-sentence must still gesture. Unlike right_context_cut it keeps the free-running
    # rollouts of rollout_windows as served, since a shorter window is still a whole window
    short_windows: float = 0.0
    short_window_frames: int = 60
    # weigh each joint's loss terms by its share of the motion's variance ("variance"), rather than
    # every z-scored channel alike ("channel"), so the arms outweigh the nearly still legs
    joint_weighting: str = "channel"
    # frames inside a labelled gesture clip weigh this many times the others in the MSE and
    # magnitude terms (weights rescaled to mean 1): about a third of the demo corpus's frames, and
    # the only ones the words predict (1: every frame alike; no effect without gesture labels)
    gesture_weight: float = 1.0
    # the word PCA is fitted on every word token ("tokens", the paper), on the mean vector of each
    # word type ("types"), so that frequent neutral words do not take the leading components, or
    # ("classes", needs gesture labels) the types' PCA behind the 8 directions that best separate the
    # gesture classes of the words in trigger phrases (speech.pca.WordPCA.fit_with_classes)
    word_pca_fit: str = "tokens"
    # free-running validation: every this many phase-2 epochs, the first free_run_windows
    # validation windows are generated on the model's own outputs (0: never)
    free_run_every: int = 0
    free_run_windows: int = 32
    # at those epochs, also export the checkpoint and sample whole validation recordings as `bodyformer
    # evaluate` does (evaluate.checkpoint_figures: FGD, semantic accuracy, strokes found, onset, speed
    # per mode), free_run_samples each with the prior's spread x free_run_prior_scale, and choose the
    # checkpoint on their choice_score; needs --corpus (its labels and recordings)
    free_run_figures: bool = False
    free_run_samples: int = 4
    free_run_prior_scale: float = 0.35
    spec_augment_max: float = 0.2  # zero up to this fraction of consecutive frames, audio and words apart
    # frame-level dropout of the decoder's pose inputs, annealed over this fraction of phase 2's steps
    # (the paper: over its warmup) and held at motion_dropout_end after it. demo v9 (and v10, fine-tuned
    # from it) ends at 0: a served sample feeds every frame of its own output, and at 0.6 the decoder never
    # trained on such inputs (it moved faster on test with 0: docs/lab/training-trials.md)
    motion_dropout_start: float = 1.0
    motion_dropout_end: float = 0.6
    motion_dropout_fraction: float = 0.25
    # ablations "w/o P" and "w/o D.P"
    pretrain: bool = True
    pretrain_decoder: bool = True
    val_fraction: float = 0.1  # windows held out by clip id when the corpus has no validation split
    seed: int = 1337
    log_every: int = 10  # steps between log.jsonl records

    # trials that lost (docs/lab/training-trials.md): a timing-free speed term, averaged weights
    RETIRED = {"speed_distribution_weight": 0.0, "speed_distribution_frames": 20, "ema_decay": 0.0}

    def __post_init__(self) -> None:
        for name, allowed in CHOICES.items():
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name}={getattr(self, name)!r}: expected one of {', '.join(allowed)}")


TRAIN_CONFIGS = {
    "paper": TrainConfig(batch_size=32, epochs_pretrain=50, epochs=1500, lr_pretrain=1e-4, lr=1e-5,
                         warmup_fraction=400 / 1500, motion_dropout_fraction=400 / 1500),
    # the default model's schedule (demo v3, trained with --epochs-pretrain 3 --epochs 30): speech-only
    # training with the alignment bias starts to follow the speech after about 300 steps at lr 1e-3
    # and batch 8, and the pose-input dropout stays high for most of phase 2 so the decoder keeps using
    # it. The magnitude loss weighs 1.0, not the paper's 0.3: with the same seed that lowered the
    # validation FGD from 116 to 105 (demo v3's card)
    "small": TrainConfig(batch_size=8, lr=1e-3, magnitude_weight=1.0, motion_dropout_fraction=0.6),
    # demo v4: v3's schedule with the latent weighed in ELBO units and sampled where the posterior
    # lives, trained on its own outputs (all pose inputs by the end of the ramp, two passes deep:
    # on validation this moved SS from 10.5 to 14.3 cm/frame and FGD from 104 to 86 against 0.5 and
    # one pass, same seed), the arms' loss weighed by their motion, word vectors
    # whose PCA is fitted on word types, a quarter of the windows without words, and checkpoints
    # chosen on free-running validation
    "small-v4": TrainConfig(batch_size=8, lr=1e-3, magnitude_weight=1.0, motion_dropout_fraction=0.6,
                            kl_units="elements", free_bits=8.0, prior_fit="aggregate", scheduled_sampling=1.0,
                            scheduled_sampling_passes=2, joint_weighting="variance", word_pca_fit="types",
                            word_dropout=0.25, free_run_every=3),
    "medium": TrainConfig(),
    "tiny": TrainConfig(batch_size=4, epochs_pretrain=1, epochs=2, lr_pretrain=1e-3, lr=1e-3, log_every=1),
}
# the v5 trial (not shipped: demo v4's card): small-v4 with half the windows' log-mel varied as other recordings would sound (gain, tilt,
# telephone band, noise floor), so that real voices without words move the body
TRAIN_CONFIGS["small-v5"] = TRAIN_CONFIGS["small-v4"].with_(vary_recording=0.5)
# the medium network on a GPU (scripts/train_gpu.py): small-v4's schedule, its epochs fitted to a time budget
TRAIN_CONFIGS["medium-v4"] = TRAIN_CONFIGS["small-v4"]
