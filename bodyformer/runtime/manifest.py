"""The model version directory's manifest (`model.json`), read and checked in one place.

Export writes it with `ModelManifest.save`, the runtime and the service read it with
`ModelManifest.load`, so the two cannot drift apart. Each fact is stated once: sizes that follow
from others (a head's width, the pose and speech widths) are properties, and `load` checks that
the graphs' shapes agree with them.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import ClassVar

from bodyformer.constants import DEFAULT_FRONT_END, FRONT_ENDS
from bodyformer.dictconfig import without_retired
from bodyformer.humanoid_bones import check_humanoid_bones, humanoid_bones_from_names

MANIFEST_FILE = "model.json"
# Everything a version directory holds besides the manifest and the graphs it names.
REQUIRED_FILES = ("prior.npz", "normalisation.npz", "word_pca.npz", "skeleton.bvh", "MODEL_CARD.md")


class ModelFileError(Exception):
    """A model file is missing or does not hold what the manifest promises."""

    def __init__(self, path: str | Path, reason: str) -> None:
        super().__init__(f"{path}: {reason}")
        self.path = str(path)
        self.reason = reason


@dataclass(frozen=True)
class TensorSpec:
    """One named graph input or output; a string in `shape` is a dynamic axis."""

    name: str
    dtype: str  # numpy dtype name: "float32", "int64"
    shape: tuple[int | str, ...]

    @classmethod
    def from_dict(cls, values: dict) -> "TensorSpec":
        return cls(name=values["name"], dtype=values["dtype"], shape=tuple(values["shape"]))


@dataclass(frozen=True)
class GraphSpec:
    file: str
    inputs: tuple[TensorSpec, ...]
    outputs: tuple[TensorSpec, ...]

    @classmethod
    def from_dict(cls, values: dict) -> "GraphSpec":
        return cls(file=values["file"],
                   inputs=tuple(TensorSpec.from_dict(v) for v in values["inputs"]),
                   outputs=tuple(TensorSpec.from_dict(v) for v in values["outputs"]))


@dataclass(frozen=True)
class Network:
    """The network's architecture (nn.BodyFormerConfig) less what the manifest states elsewhere:
    its width d_model is `latent_dim` (eta is added to the embedded poses, so the two are one size),
    its window `window_frames`, its pose width 6 x joints, its speech width the feature layout's."""

    n_heads: int
    n_encoder_layers: int
    n_decoder_layers: int
    d_ff: int
    posterior_ff: int
    dropout: float
    use_mpe: bool = True
    use_audio: bool = True
    use_words: bool = True
    alignment_bias: bool = False
    RETIRED: ClassVar[dict[str, object]] = {"posterior_positions": True}  # nn.config.BodyFormerConfig's


# BodyFormerConfig's fields that are not Network's, and the manifest field or property stating each
STATED_ELSEWHERE = {"d_model": "latent_dim", "window": "window_frames", "pose_dim": "pose_dim",
                    "speech_dim": "speech_dim"}
_OPTIONAL = {"training_data", "licence", "evaluation", "created", "humanoid_bones", "speech_front_end",
             "gesture_tags", "gestures", "encoder_context_frames", "style_dims", "styles"}


@dataclass(frozen=True)
class ModelManifest:
    name: str
    version: int
    fps: int
    audio_rate: int
    feature_layout: dict[str, list[int]]  # {"mel": [0, 27], "words": [27, 59]}
    joint_names: tuple[str, ...]
    parents: tuple[int, ...]
    window_frames: int  # the decoder's cache length: one window decodes at most this many frames
    seed_frames: int  # frames carried from one window into the next as a teacher-forced prefix
    latent_dim: int  # size of eta
    text_encoder: str  # relative to the model store
    pause_seconds: float  # the pause that splits utterances when computing speaking modes
    graphs: dict[str, GraphSpec]  # "encoder", "decoder_step"
    network: Network  # layers, heads and feed-forward sizes: the caches' shapes and FLOP counts
    training_data: str = ""
    licence: str = ""
    evaluation: dict = field(default_factory=dict)
    created: str = ""
    # each joint's VRM 1.0 humanoid bone name, "" for none; manifests written before it had one
    # get it from the joint names (motion.humanoid)
    humanoid_bones: tuple[str, ...] = ()
    # what the model hears of the log-mel (speech.front_end); manifests written before it had one heard it as computed
    speech_front_end: str = DEFAULT_FRONT_END
    # the frames a live stream's window holds, so its encoder hears at most that many a chunk, for a model
    # trained on windows that short (issue 43; runtime.decoding.LiveDecoder); None: window_frames
    encoder_context_frames: int | None = None
    # the file of the gesture tags' word directions (speech.gesture_tags), "" for a version without them,
    # and the classes it holds (checked against the file when the model loads)
    gesture_tags: str = ""
    gestures: tuple[str, ...] = ()
    # the latent's last style_dims are its style half (trained on another window of the same recording:
    # what a recording keeps); 0: no split is known (versions exported before it was written)
    style_dims: int = 0
    # the styles the prior's components are named by (issue 41): {name, description, components: [k, ...]},
    # none for versions exported before styles had names
    styles: tuple[dict, ...] = ()

    def __post_init__(self) -> None:
        if not self.humanoid_bones:
            object.__setattr__(self, "humanoid_bones", humanoid_bones_from_names(self.joint_names))

    @property
    def num_joints(self) -> int:
        return len(self.joint_names)

    @property
    def pose_dim(self) -> int:
        """A pose's width: the 6D rotation of every joint."""
        return 6 * self.num_joints

    @property
    def speech_dim(self) -> int:
        """A frame's speech feature width: the end of the feature layout's last column range."""
        return max(stop for _, stop in self.feature_layout.values())

    @property
    def head_dim(self) -> int:
        return self.latent_dim // self.network.n_heads

    def input_spec(self, graph: str, name: str) -> TensorSpec:
        """The named input of a graph ("encoder", "decoder_step")."""
        return next(spec for spec in self.graphs[graph].inputs if spec.name == name)

    @classmethod
    def load(cls, directory: str | Path) -> "ModelManifest":
        """Read `directory/model.json` and check that the files it names are there."""
        directory = Path(directory)
        path = directory / MANIFEST_FILE
        try:
            values = json.loads(path.read_text())
        except FileNotFoundError:
            raise ModelFileError(path, "no manifest") from None
        except (OSError, ValueError) as error:
            raise ModelFileError(path, f"unreadable manifest: {error}") from None
        known = {f.name for f in fields(cls)}
        missing = [f.name for f in fields(cls) if f.name not in values and f.name not in _OPTIONAL]
        if missing:
            raise ModelFileError(path, f"manifest lacks {missing}")
        try:
            manifest = cls(**{
                **{k: v for k, v in values.items() if k in known},
                "joint_names": tuple(values["joint_names"]),
                "parents": tuple(int(p) for p in values["parents"]),
                "humanoid_bones": tuple(values.get("humanoid_bones", ())),
                "gestures": tuple(values.get("gestures", ())),
                "styles": tuple(values.get("styles", ())),
                "graphs": {k: GraphSpec.from_dict(v) for k, v in values["graphs"].items()},
                "network": Network(**without_retired(values["network"], Network.RETIRED, "this manifest's network")),
            })
        except (KeyError, TypeError, ValueError) as error:
            raise ModelFileError(path, f"malformed manifest: {error!r}") from None
        manifest._check(directory)
        return manifest

    def _check(self, directory: Path) -> None:
        path = directory / MANIFEST_FILE
        if len(self.parents) != len(self.joint_names):
            raise ModelFileError(path, "joint_names and parents differ in length")
        try:
            check_humanoid_bones(self.joint_names, self.humanoid_bones)
        except ValueError as error:
            raise ModelFileError(path, f"humanoid_bones: {error}") from None
        if self.speech_front_end not in FRONT_ENDS:
            raise ModelFileError(path, f"speech_front_end {self.speech_front_end!r} is not one of {list(FRONT_ENDS)}")
        if str(self.version) != directory.name:
            raise ModelFileError(path, f"version {self.version} is not the directory name {directory.name!r}")
        if not 0 <= self.seed_frames < self.window_frames:
            raise ModelFileError(path, f"seed_frames {self.seed_frames} not in [0, window_frames)")
        context = self.encoder_context_frames
        if context is not None and (type(context) is not int or not self.seed_frames < context <= self.window_frames):
            raise ModelFileError(path, f"encoder_context_frames {context!r} is not a whole number in "
                                       f"(seed_frames, window_frames] = ({self.seed_frames}, {self.window_frames}]")
        for graph in ("encoder", "decoder_step"):
            if graph not in self.graphs:
                raise ModelFileError(path, f"no {graph!r} graph")
        if bool(self.gesture_tags) != bool(self.gestures):
            raise ModelFileError(path, "gesture_tags names a file and gestures its classes: give both or neither")
        for name in [g.file for g in self.graphs.values()] + list(REQUIRED_FILES) + \
                ([self.gesture_tags] if self.gesture_tags else []):
            if not (directory / name).is_file():
                raise ModelFileError(directory / name, "missing")
        if self.latent_dim % self.network.n_heads:
            raise ModelFileError(path, f"latent_dim {self.latent_dim} is not a multiple of n_heads {self.network.n_heads}")
        self._check_graph_shapes(path)

    def _check_graph_shapes(self, path: Path) -> None:
        """The graphs' fixed axes against the sizes stated above (dynamic axes are names)."""
        step = {spec.name: spec.shape for spec in self.graphs["decoder_step"].inputs}
        expected = {"prev_pose": (-1, self.pose_dim), "eta": (-1, self.latent_dim),
                    **{f"self_k.{i}": (1, self.network.n_heads) for i in range(self.network.n_decoder_layers)},
                    **{f"self_v.{i}": (-1, self.head_dim) for i in range(self.network.n_decoder_layers)}}
        for name, (axis, size) in expected.items():
            if name not in step:
                raise ModelFileError(path, f"the decoder_step graph has no input {name!r}")
            if step[name][axis] != size:
                raise ModelFileError(path, f"decoder_step input {name!r} has shape {list(step[name])}, "
                                           f"not {size} on axis {axis}")
        speech = self.input_spec("encoder", "speech").shape
        if speech[-1] != self.speech_dim:
            raise ModelFileError(path, f"encoder input 'speech' is {speech[-1]} wide; the feature layout {self.speech_dim}")

    def to_dict(self) -> dict:
        """The manifest as written; without an encoder context, as before there could be one."""
        values = asdict(self)
        if values["encoder_context_frames"] is None:
            del values["encoder_context_frames"]
        return values

    def save(self, directory: str | Path) -> Path:
        path = Path(directory) / MANIFEST_FILE
        path.write_text(json.dumps(self.to_dict(), indent=2) + "\n")
        return path
