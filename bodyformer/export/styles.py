"""Named styles for a prior with one component per training recording (`export --prior styles`, issue 41).

A recording's style is its corpus label (labels.json `recordings[i].style`, e.g. `dataset-1/proud`); its
name is the part after the dataset, so one style recorded in both Bandai Namco datasets (normal,
active, feminine) is one name. Styles only held-out recordings have cannot be chosen by name.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

MIRRORED = "/mirrored"  # the suffix of a recording's id for its windows mirrored left for right

# one line each, as the Bandai Namco Research Motion Dataset's style labels mean them
DESCRIPTIONS = {
    "active": "lively and energetic, large quick movements",
    "angry": "tense and forceful, sharp emphatic strokes",
    "childish": "playful and restless, like a child",
    "chimpira": "a swaggering street tough, loose and provocative",
    "elderly": "slow and careful, small movements with a stoop",
    "exhausted": "drained, heavy arms that barely lift",
    "feminine": "graceful and soft, gestures close to the body",
    "giant": "heavy and broad, slow sweeping movements",
    "happy": "cheerful and bouncy, open gestures",
    "masculine": "broad and firm, planted stance",
    "masculinity": "assertive and broad-shouldered, strong gestures",
    "musical": "theatrical, as on a musical stage, flowing and expansive",
    "normal": "neutral everyday manner",
    "not-confident": "hesitant and withdrawn, small gestures",
    "old": "aged and stiff, slow small movements",
    "proud": "chest out and upright, deliberate gestures",
    "sad": "low and slumped, slow gestures",
    "tired": "weary, low energy and slow",
    "youthful": "light and brisk, like a young person",
}


def style_name(label: str) -> str:
    """`dataset-1/normal` -> `normal`."""
    return label.rsplit("/", 1)[-1]


def named_styles(recording_ids: np.ndarray, labels_file: Path) -> tuple[dict, ...]:
    """The manifest's `styles` for a recording mixture over `recording_ids` (one component per distinct
    id, in sorted order, as runtime.prior.recording_mixture_prior makes them): each style's name, its
    description and its components. ValueError for a recording the labels lack."""
    labels = {r["id"]: r.get("style", "") for r in json.loads(Path(labels_file).read_text())["recordings"]}
    components: dict[str, list[int]] = {}
    for k, component in enumerate(np.unique(np.asarray(recording_ids))):
        recording = component.removesuffix(MIRRORED)  # a recording mirrored keeps its style
        if recording not in labels:
            raise ValueError(f"{labels_file}: no recording {recording!r}")
        if labels[recording]:
            components.setdefault(style_name(labels[recording]), []).append(k)
    return tuple({"name": name, "description": DESCRIPTIONS.get(name, name), "components": ks}
                 for name, ks in sorted(components.items()))
