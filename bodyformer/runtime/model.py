"""GestureModel: one model version directory served with onnxruntime (never torch).

Lifecycle as in KServe: `load()` opens the sessions, `ready`, `unload()`. A request is
features (preprocess) -> generate (predict) -> quaternions / bvh (postprocess).

Generation: the N samples run as one batch. Sample i draws its noise eta from
`numpy.random.default_rng(seed + i)` scaled by `temperature`, so a seed fixes its motion byte for
byte whatever N is. Audio longer than the window is decoded in overlapping windows
(runtime.decoding, which live streams share: runtime.live_generation).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np

from bodyformer.constants import MODE_NAMES
from bodyformer.motion.bvh import BVH, read_bvh
from bodyformer.motion.rotations import matrix_to_sixd
from bodyformer.motion.resample import resample_rotations
from bodyformer.runtime.decoding import ClipDecoder, LiveDecoder, Prefix, WindowInputs
from bodyformer.runtime.direction import (REFERENCE_STYLE, Continuation, ContinuationError, Direction, DirectionError,
                                          Latents, end_weights)
from bodyformer.runtime.live_generation import LiveGeneration
from bodyformer.runtime.manifest import ModelFileError, ModelManifest
from bodyformer.runtime.output import AnimationFiles, sixd_to_rotations, to_bvh, to_quaternions
from bodyformer.runtime.prior import PriorFileError, load_prior
from bodyformer.runtime.sessions import StepDecoder, create_session
from bodyformer.runtime.step_engine import StepEngine
from bodyformer.runtime.stepping import Stepper
from bodyformer.runtime.store import text_encoder_dir
from bodyformer.speech.features import SpeechFeatures, SpeechFeaturizer
from bodyformer.speech.gesture_tags import GestureTags
from bodyformer.speech.pca import WordPCA
from bodyformer.speech.words import Word


@dataclass(frozen=True)
class Generation:
    rotations: np.ndarray  # [N, T, J, 3, 3] float32 local joint rotations
    seeds: tuple[int, ...]  # sample i used seed + i
    fps: int
    latents: Latents | None = None  # what each sample drew (its continuation's latent, its style)


@dataclass(frozen=True)
class MotionChunk:
    start_frame: int
    rotations: np.ndarray  # [N, t, J, 3, 3] float32
    mode: np.ndarray | None = None  # [t] int8: each frame's speaking mode, where only the chunk knows it (live)

    def mode_names(self) -> list[str] | None:
        return None if self.mode is None else [MODE_NAMES[m] for m in self.mode]


def _load_npz(path: Path, keys: tuple[str, ...]) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as data:
            return {key: data[key].astype(np.float32) for key in keys}
    except (OSError, ValueError, KeyError) as error:
        raise ModelFileError(path, f"unreadable or lacks {keys}: {error}") from None


class GestureModel:
    def __init__(self, directory: str | Path, threads: int = 1, step_engine: bool = True,
                 encoder_context_frames: int | None = None) -> None:
        """`step_engine`: batch the decoder steps of all this model's generations (runtime.step_engine),
        where the version has decoder_batch.onnx; off, each generation steps alone.
        `encoder_context_frames`: the frames of a live stream's window, instead of the manifest's (None: its
        own), to try a bounded encoder cost on a model trained without one (runtime.decoding.LiveDecoder)."""
        self.directory = Path(directory)
        self.threads = threads
        self.step_engine = step_engine
        self.manifest = ModelManifest.load(self.directory)
        m = self.manifest
        context = self.encoder_context_frames = (m.encoder_context_frames if encoder_context_frames is None
                                                 else encoder_context_frames)
        if context is not None and not m.seed_frames < context <= m.window_frames:
            raise ValueError(f"an encoder context of {context} frames is not in (seed_frames, window_frames] = "
                             f"({m.seed_frames}, {m.window_frames}]")
        self._encoder = self._decoder = self._engine = self._posterior = None
        self._featurizer: SpeechFeaturizer | None = None

    @property
    def ready(self) -> bool:
        return self._decoder is not None

    @property
    def engine_counts(self) -> tuple[int, int, float] | None:
        """(decoder steps run, rows they served, seconds spent in them) by this version's step engine since
        it loaded: rows / steps is the mean batch; the seconds, one thread's, near the wall time mean that
        thread is saturated. None without an engine (turned off, or a version without decoder_batch)."""
        engine = self._engine
        return None if engine is None else (engine.batches, engine.rows_served, engine.step_seconds)

    @property
    def growing_cache(self) -> bool:
        """Whether the decoder graph's self-attention cache axis is dynamic (see runtime.sessions);
        graphs exported before it could grow have the window's length fixed."""
        keys = self.manifest.input_spec("decoder_step", "self_k.0")
        return isinstance(keys.shape[-1], str)

    def load(self, profile_prefix: str | None = None) -> None:
        """Open both sessions and read the small arrays. `profile_prefix` turns on onnxruntime
        profiling of the decoder step (for `bodyformer bench --profile`)."""
        m, d = self.manifest, self.directory
        try:
            self.prior = load_prior(d / "prior.npz", m.latent_dim)
        except PriorFileError as error:
            raise ModelFileError(d / "prior.npz", str(error)) from None
        self._norm = _load_npz(d / "normalisation.npz", ("speech_mean", "speech_std", "motion_mean", "motion_std"))
        try:
            self.skeleton: BVH = read_bvh(d / "skeleton.bvh")
        except ValueError as error:
            raise ModelFileError(d / "skeleton.bvh", str(error)) from None
        if self.skeleton.skeleton.names != m.joint_names:
            raise ModelFileError(d / "skeleton.bvh", "its joints are not the manifest's joint_names")
        self.animation_files = AnimationFiles(self.skeleton, m.humanoid_bones, sixd_to_rotations(self._norm["motion_mean"]),
                                              m.fps, f"{m.name}-v{m.version}")
        self._featurizer = self._open_featurizer()
        self._encoder = create_session(d / m.graphs["encoder"].file, self.threads)
        self._decoder = create_session(d / m.graphs["decoder_step"].file, self.threads, profile_prefix)
        self._silence, self.start_pose = self._start_frames()
        self._posterior = create_session(d / m.graphs["posterior"].file, self.threads) if "posterior" in m.graphs else None
        if self.step_engine and "decoder_batch" in m.graphs:
            n = m.network
            self._engine = StepEngine(create_session(d / m.graphs["decoder_batch"].file, self.threads),
                                      n.n_decoder_layers, n.n_heads, m.head_dim, m.window_frames, m.pose_dim,
                                      m.latent_dim, self._decoder if self.growing_cache else None)

    def _start_frames(self) -> tuple[Prefix, np.ndarray]:
        """(a continuation's prefix inputs: the speech of silence over the frames a token holds, with
        no poses yet; the start pose [P] normalised: what the decoder makes first from that silence at
        the prior's mean latent, the pose end_pose=start returns to)."""
        m = self.manifest
        frames = self.continuation_frames
        silence = self.features(np.zeros(frames * m.audio_rate // m.fps, np.float32), None)
        speech = self.normalised_speech(silence)[None, :frames]
        mode = silence.mode.astype(np.int64)[None, :frames]
        mode_time = silence.mode_time.astype(np.float32)[None, :frames]
        cross = self._encoder.run(None, {"speech": speech, "mode": mode, "mode_time": mode_time})
        stepper = StepDecoder(self._decoder, 1, m.network.n_decoder_layers, m.network.n_heads, m.head_dim,
                              m.window_frames, m.pose_dim, m.latent_dim, self.growing_cache)
        poses: list[np.ndarray] = []
        stepper.start(cross, self.prior.mu[None])
        stepper.run(mode[0, :1], mode_time[0, :1], lambda pose: poses.append(pose[0].copy()))
        stepper.release()
        return Prefix(np.zeros((1, 0, m.pose_dim), np.float32), speech, mode, mode_time), poses[0]

    @property
    def continuation_frames(self) -> int:
        """The last frames a continuation token holds: as many as a clip window's take-over forces."""
        m = self.manifest
        return max(1, m.seed_frames - m.seed_frames // 2)

    def unload(self) -> None:
        self._encoder = self._decoder = self._featurizer = self._engine = self._posterior = None

    def end_profiling(self) -> str:
        """Stop decoder profiling; returns the trace file."""
        return self._require()[1].end_profiling()

    def _require(self):
        if self._decoder is None:
            raise RuntimeError(f"model {self.manifest.name}/{self.manifest.version} is not loaded")
        return self._encoder, self._decoder

    # --- preprocess ---------------------------------------------------------------------------------

    def _open_featurizer(self) -> SpeechFeaturizer:
        from bodyformer.speech.text_encoder import TextEncoder  # onnxruntime + tokenizers

        m = self.manifest
        encoder_dir = text_encoder_dir(self.directory, m)
        if not (encoder_dir / "model.onnx").is_file():
            raise ModelFileError(encoder_dir, f"the text encoder '{m.text_encoder}' named by the manifest is missing "
                                              "from the model store")
        featurizer = SpeechFeaturizer(TextEncoder.load(encoder_dir, self.threads),
                                      WordPCA.load(self.directory / "word_pca.npz"), m.audio_rate, m.fps,
                                      m.pause_seconds, m.speech_front_end, self._gesture_tags())
        featurizer.compute(np.zeros(m.audio_rate // 2, np.float32), [Word("warm", 0.1, 0.3)])  # librosa's lazy imports
        return featurizer

    def _gesture_tags(self) -> GestureTags | None:
        """The version's gesture tags, None where its manifest names none."""
        m = self.manifest
        if not m.gesture_tags:
            return None
        path = self.directory / m.gesture_tags
        try:
            tags = GestureTags.load(path)
        except (OSError, ValueError) as error:
            raise ModelFileError(path, str(error)) from None
        if tags.classes != m.gestures:
            raise ModelFileError(path, f"its classes {list(tags.classes)} are not the manifest's gestures {list(m.gestures)}")
        return tags

    @property
    def featurizer(self) -> SpeechFeaturizer:
        """The loaded featurizer (a live stream's features are computed from it)."""
        if self._featurizer is None:
            raise RuntimeError(f"model {self.manifest.name}/{self.manifest.version} is not loaded")
        return self._featurizer

    def features(self, audio: np.ndarray, words: list[Word] | None = None) -> SpeechFeatures:
        """Speech features of mono float32 audio at manifest.audio_rate (+ word timings)."""
        return self.featurizer.compute(audio, words)

    # --- predict ------------------------------------------------------------------------------------

    def normalised_speech(self, features: SpeechFeatures) -> np.ndarray:
        """[T,59] float32: the features as the network sees them."""
        n = self._norm
        return ((features.features - n["speech_mean"]) / n["speech_std"]).astype(np.float32)

    def sample_eta(self, num_samples: int, seed: int, temperature: float) -> np.ndarray:
        """[N, d]: sample i from its own generator seeded seed + i (runtime.prior)."""
        return self.prior.sample(num_samples, seed, temperature)

    @property
    def style_names(self) -> tuple[str, ...]:
        return tuple(style["name"] for style in self.manifest.styles)

    def latents(self, num_samples: int, seed: int, temperature: float, direction: Direction | None = None) -> Latents:
        """Each sample's eta and the style it drew: from the prior (the named style's part of it, by
        `style_strength`), then with a continuation's style half (its whole latent where the version
        names no style half) unless a style is asked for. DirectionError naming the field at fault."""
        direction = direction or Direction()
        m = self.manifest
        names = self.style_names
        components = None
        if direction.style is not None:
            if not names:
                raise DirectionError(f"{m.name} v{m.version} has no named styles (its export predates them); "
                                     "leave `style` out, or use a version that lists `styles`", "style")
            if direction.style not in names:
                raise DirectionError(f"style {direction.style!r} is not one of this model's: {', '.join(names)}",
                                     "style")
            components = np.asarray(m.styles[names.index(direction.style)]["components"])
        if not 0 <= direction.style_strength <= 1:
            raise DirectionError(f"style_strength {direction.style_strength} is not between 0 and 1", "style_strength")
        eta, drawn = self.prior.draw(num_samples, seed, temperature, components, direction.style_strength)
        owner = {k: style["name"] for style in m.styles for k in style["components"]}
        styles = [owner.get(int(k), "") for k in drawn]
        kept = direction.continuation
        if direction.style_latent is not None:  # a reference clip's style half, for every sample
            eta[:, m.latent_dim - m.style_dims:] = direction.style_latent
            styles = [REFERENCE_STYLE] * num_samples
        elif kept is not None and direction.style is None:
            split = m.latent_dim - (m.style_dims or m.latent_dim)  # the style half's first dimension
            eta[:, split:] = kept.latent[split:]
            styles = [kept.style] * num_samples
        return Latents(eta.astype(np.float32), tuple(styles))

    def style_latent(self, clip: bytes) -> np.ndarray:
        """A reference clip's style half [style_dims]: a BVH holding the model's joints (any others are
        left out), at any frame rate, encoded by the posterior with the modes of continuous speech, its
        mean over the clip's windows, spread as the prior's style half is. DirectionError naming
        style_reference for a clip, or a version, that cannot give one."""
        m = self.manifest
        if self._posterior is None or not m.style_dims:
            raise DirectionError(f"{m.name} v{m.version} has no posterior graph with a style half (exported before "
                                 "style references); use a version that has one, or `style`", "style_reference")
        try:
            text = clip.decode("utf-8", errors="replace").replace("\r\n", "\n")
            clip_bvh = read_bvh(text if "\n" in text else text + "\n")  # text, never a path
            missing = [name for name in m.joint_names if name not in clip_bvh.skeleton.names]
            if missing:
                raise ValueError(f"it lacks the model's joints {missing[:5]}{' ...' if len(missing) > 5 else ''}: "
                                 "until avatars' bone mapping serves references, give a BVH on the model's skeleton")
            clip_bvh = clip_bvh.subset(list(m.joint_names))
            rotations = clip_bvh.rotations()
            if clip_bvh.fps != m.fps:
                rotations, _ = resample_rotations(rotations, clip_bvh.root_positions(), clip_bvh.fps, m.fps)
        except ValueError as error:  # BVHError among them
            raise DirectionError(f"style_reference: {error}", "style_reference") from None
        if len(rotations) < 2:
            raise DirectionError("style_reference: the clip has fewer than 2 frames at the model's rate",
                                 "style_reference")
        n = self._norm
        poses = ((matrix_to_sixd(rotations).reshape(len(rotations), -1) - n["motion_mean"]) / n["motion_std"])
        means = []
        for start in range(0, len(poses), m.window_frames):  # whole windows, as the posterior was trained on
            window = poses[start:start + m.window_frames].astype(np.float32)[None]
            T = window.shape[1]
            speech = np.full((1, T), MODE_NAMES.index("SS"), np.int64)  # continuous speech: one SS segment
            mu, _ = self._posterior.run(None, {"motion": window, "mode": speech,
                                               "mode_time": np.arange(T, dtype=np.float32)[None]})
            means.append(mu[0] * T)
        mu = np.sum(means, axis=0) / len(poses)
        split = m.latent_dim - m.style_dims
        scale = np.float32(m.evaluation.get("style_prior_scale", m.evaluation.get("prior_scale", 1.0)))
        prior = self.prior.mu[split:]
        return (prior + scale * (mu[split:] - prior)).astype(np.float32)

    def continuation(self, token: str) -> Continuation:
        """A continuation token read and checked against this version; ContinuationError otherwise."""
        m = self.manifest
        kept = Continuation.decode(token)
        if (kept.model, kept.version) != (m.name, m.version):
            raise ContinuationError(f"the token is from {kept.model} v{kept.version}; this request runs on "
                                    f"{m.name} v{m.version}: continue on the model version that made it")
        if kept.poses.shape[1] != m.pose_dim or len(kept.latent) != m.latent_dim or \
                not 0 < len(kept.poses) <= self.continuation_frames:
            raise ContinuationError("the token's frames or latent do not fit this model version")
        return kept

    def continuation_tokens(self, tail: np.ndarray, latents: Latents) -> list[str]:
        """Each sample's continuation token from its last frames' rotations tail [N,t,J,3,3] (those beyond
        `continuation_frames` are dropped) and its latent."""
        n, m = self._norm, self.manifest
        tail = tail[:, -self.continuation_frames:]
        sixd = matrix_to_sixd(tail).reshape(*tail.shape[:2], -1)  # [N,t,6J]
        poses = ((sixd - n["motion_mean"]) / n["motion_std"]).astype(np.float32)
        return [Continuation(m.name, m.version, poses[i], latents.eta[i], latents.styles[i]).encode()
                for i in range(len(poses))]

    def _prefix(self, direction: Direction | None, num_samples: int) -> Prefix | None:
        """The frames a continuation starts from, as every sample's decoding prefix."""
        kept = direction.continuation if direction is not None else None
        if kept is None:
            return None
        K, silence = len(kept.poses), self._silence
        poses = np.repeat(kept.poses[None], num_samples, axis=0)  # [N,K,P]
        return Prefix(poses, silence.speech[:, -K:], silence.mode[:, -K:], silence.mode_time[:, -K:])

    def step_decoder(self, num_samples: int) -> Stepper:
        """A stepper for `num_samples` samples over this model's window: rows of the step engine where
        there is one, else a StepDecoder of their own."""
        if self._engine is not None:
            return self._engine.decoder(num_samples)
        m = self.manifest
        return StepDecoder(self._require()[1], num_samples, m.network.n_decoder_layers, m.network.n_heads,
                           m.head_dim, m.window_frames, m.pose_dim, m.latent_dim, self.growing_cache)

    def _decoder_arguments(self, inputs: WindowInputs, eta: np.ndarray, chunk_frames: int) -> tuple:
        """What a ClipDecoder and a LiveDecoder both take, for one generation of eta [N,d] fed by `inputs`."""
        if len(eta) < 1 or chunk_frames < 1:
            raise ValueError("num_samples and chunk_frames must be at least 1")
        m = self.manifest
        return (self._require()[0], self.step_decoder(len(eta)), eta, inputs, m.window_frames, m.seed_frames,
                chunk_frames)

    def clip_decoder(self, inputs: WindowInputs, eta: np.ndarray, chunk_frames: int,
                     prefix: Prefix | None = None) -> ClipDecoder:
        """The decoding state of a whole clip whose encoder inputs come from `inputs`."""
        return ClipDecoder(*self._decoder_arguments(inputs, eta, chunk_frames), prefix)

    def live_decoder(self, inputs: WindowInputs, eta: np.ndarray, chunk_frames: int, lookahead: int,
                     prefix: Prefix | None = None) -> LiveDecoder:
        """The decoding state of a live stream whose encoder inputs come from `inputs` as speech arrives;
        a frame is decoded once `lookahead` frames past it have arrived."""
        return LiveDecoder(*self._decoder_arguments(inputs, eta, chunk_frames), lookahead, prefix,
                           context=self.encoder_context_frames)

    def generate_stream(self, features: SpeechFeatures, num_samples: int = 1, seed: int = 0,
                        temperature: float = 1.0, chunk_frames: int = 20,
                        direction: Direction | None = None) -> Iterator[MotionChunk]:
        """Decode and yield MotionChunks of at most `chunk_frames` frames as they are made, directed by
        `direction` (runtime.direction: its continuation, style and end pose)."""
        self._require()
        T = len(features.features)
        if T == 0:
            raise ValueError("no frames to generate: the audio is shorter than one frame")
        speech = self.normalised_speech(features)[None]  # [1,T,59]
        mode = features.mode.astype(np.int64)[None]  # [1,T]
        mode_time = features.mode_time.astype(np.float32)[None]

        def inputs(start: int, stop: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            return speech[:, start:stop], mode[:, start:stop], mode_time[:, start:stop]

        eta = self.latents(num_samples, seed, temperature, direction).eta
        decoder = self.clip_decoder(inputs, eta, chunk_frames, self._prefix(direction, num_samples))
        pull = end_weights(self.manifest.fps, T) if direction is not None and direction.end_pose == "start" else None
        try:
            for start, poses in decoder.decode(T):
                if pull is not None:  # end_pose=start: the last second drawn to the start pose
                    w = pull[start:start + poses.shape[1], None]
                    poses = (1 - w) * poses + w * self.start_pose
                yield self.motion_chunk(start, poses)
        finally:
            decoder.close()

    def live(self, source_rate: int, num_samples: int = 1, seed: int = 0, temperature: float = 1.0,
             lookahead_seconds: float = 0.5, chunk_frames: int = 20, direction: Direction | None = None) -> LiveGeneration:
        """A generation fed audio (mono float32 at `source_rate`) and words as they arrive, continuing
        and styled as `direction` says (its end pose needs the whole clip: live streams ignore it)."""
        return LiveGeneration(self, source_rate, self.latents(num_samples, seed, temperature, direction),
                              lookahead_seconds, chunk_frames, self._prefix(direction, num_samples))

    def motion_chunk(self, start: int, poses: np.ndarray) -> MotionChunk:
        """Normalised poses [N,t,6J] (the decoder's own space) from frame `start` as rotations."""
        sixd = poses * self._norm["motion_std"] + self._norm["motion_mean"]  # [N,t,6J]
        return MotionChunk(start, sixd_to_rotations(sixd))

    def generate(self, features: SpeechFeatures, num_samples: int = 1, seed: int = 0,
                 temperature: float = 1.0, direction: Direction | None = None) -> Generation:
        """N whole sequences: rotations [N, T, J, 3, 3], and what each sample drew."""
        chunks = [c.rotations for c in self.generate_stream(features, num_samples, seed, temperature,
                                                            self.manifest.window_frames, direction)]
        return Generation(np.concatenate(chunks, axis=1), tuple(seed + i for i in range(num_samples)),
                          self.manifest.fps, self.latents(num_samples, seed, temperature, direction))

    # --- postprocess --------------------------------------------------------------------------------

    def quaternions(self, rotations: np.ndarray) -> np.ndarray:
        """Rotations [..., J, 3, 3] -> float32 quaternions [..., J, 4] (w, x, y, z), w >= 0."""
        return to_quaternions(rotations)

    def bvh(self, rotations: np.ndarray) -> str:
        """One sample's rotations [T, J, 3, 3] as BVH text on this model's reference skeleton."""
        return to_bvh(self.skeleton, rotations, self.manifest.fps)

    def glb(self, rotations: np.ndarray, seeds: list[int], extras: dict) -> bytes:
        """Samples' rotations [N, T, J, 3, 3] as one glTF binary, one animation per sample."""
        return self.animation_files.glb(rotations, seeds, extras)

    def vrma(self, rotations: np.ndarray, seed: int, extras: dict) -> bytes:
        """One sample's rotations [T, J, 3, 3] as VRM Animation 1.0; ValueError for a non-humanoid skeleton."""
        return self.animation_files.vrma(rotations, seed, extras)
