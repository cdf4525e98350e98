"""The demo speech-gesture corpus: espeak-ng speech over an idle body, with captured gestures on
the words that call for them ("goodbye" with a wave, "this way" with a guiding arm).

A recording is a run of utterances and silent gaps. An utterance is one short remark or two or
three sentences; some hold one gesture phrase from the lexicon. The gesture's stroke lands on
its phrase with a random lead or lag and is crossfaded into the idle base. It retracts when its
utterance ends (corpus v3): played whole, a captured take ran on a median 2.3 s past its
utterance (up to 7 s), and a model cannot learn an end that nothing in the speech announces, so
it held the hand up instead. Every recording
draws from its own random stream (seed, index), so the corpus is the same for a seed whatever
the order or number of worker processes.

Demo corpus v4 (built for demo v13 into corpus/demo-v13) speaks with Flite's and Festival's voices beside espeak-ng's (data.tts), places
over forty phrasings a class in families and context sentences (data.lexicon), and can keep an
earlier corpus's test split as a fixed benchmark (`fixed_test`): its files and labels are copied
unchanged, and the recordings its plan would have made for test go to `test-phrasings`, which
holds the new held-out families, contexts and voices.
"""
from __future__ import annotations

import json
import multiprocessing
import shutil
import time
from collections import Counter
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import soundfile as sf
from tqdm import tqdm

from bodyformer.constants import AUDIO_RATE, FPS
from bodyformer.data import beats, lexicon
from bodyformer.data.blend import crossfade
from bodyformer.data.espeak import Utterance, Voice
from bodyformer.data.genea_reader import LABELS_FILE, PHRASINGS_SPLIT, SPLITS
from bodyformer.data.tts import APPLIES, Speaker, engine_of
from bodyformer.data.gesture_clips import LICENCE, ClipLibrary, GestureClip, Motion, load_clips
from bodyformer.data.idle import idle_motion
from bodyformer.motion.bvh import BVH, write_bvh
from bodyformer.motion.skeleton import Skeleton, sub_skeleton
from bodyformer.speech.words import Word, write_words_tsv

# Each block of ten recordings: eight for training, one each for validation and test.
_SPLIT_PATTERN = ("train", "val", "test", "train", "train", "train", "train", "train", "train", "train")
# Voice names as libespeak-ng's espeak_SetVoiceByName takes them ("en" is British English).
# Flite's and Festival's as engine:voice (data.tts).
DEFAULT_VOICES = ("en-us", "en-us+m3", "en-us+f2", "en", "en+f3", "en-gb-x-rp+m1", "en-us+f4", "en+m4",
                  "flite:kal16", "flite:rms", "flite:slt", "festival:cmu_us_slt_arctic_hts")
HELD_OUT_VOICES = ("en-gb-scotland+f2", "en-029+m2", "flite:awb")
# A recording's engine is drawn first, by these shares, then one of its voices: espeak-ng has eight
# voices to Festival's one, and a uniform draw over voices would leave the corpus mostly espeak-ng's.
ENGINE_SHARES = {"espeak": 0.5, "flite": 0.3, "festival": 0.2}
HELD_OUT_STYLES = ("dataset-1/giant", "dataset-1/chimpira", "dataset-2/exhausted")


@dataclass(frozen=True)
class CorpusConfig:
    source: Path
    out: Path
    hours: float = 2.0
    seed: int = 0
    voices: tuple[str, ...] = DEFAULT_VOICES
    engine_shares: dict[str, float] = field(default_factory=lambda: dict(ENGINE_SHARES))
    held_out_voices: tuple[str, ...] = HELD_OUT_VOICES  # heard only in val and test
    held_out_styles: tuple[str, ...] = HELD_OUT_STYLES  # motion styles seen only in val and test
    recording_seconds: tuple[float, float] = (20.0, 60.0)
    gesture_probability: float = 0.55  # of an utterance holding one gesture phrase
    held_out_probability: float = 0.5  # in val and test, of a held-out phrase, voice or style
    short_probability: float = 0.35  # of an utterance being a single short sentence
    lag_seconds: tuple[float, float] = (-0.3, 0.2)  # stroke start minus phrase start
    fade_seconds: float = 0.3
    # a gesture's clip is cut this long after its utterance's last word (None: every clip plays to
    # its end, demo corpus v2), but never before `least_stroke_seconds` of its stroke, and then
    # retracts to the idle pose over `retract_seconds`
    end_after_utterance_seconds: float | None = 0.3
    least_stroke_seconds: float = 1.5
    retract_seconds: float = 0.5
    gap_seconds: tuple[float, float] = (0.6, 1.6)
    long_gap_seconds: tuple[float, float] = (2.0, 5.0)
    long_gap_probability: float = 0.25
    rate_wpm: tuple[int, int] = (140, 210)
    beats: bool = True  # beat gestures on stressed syllables (demo corpus v2; v1 had none)
    # takes 1 to 10 of each content and style: the subset in ../shared, so a clone of the dataset's
    # repository gives the same corpus
    max_take: int | None = 10
    pitch: tuple[int, int] = (30, 70)
    workers: int = 1
    # an earlier corpus whose test split is copied unchanged (a fixed benchmark); the plan's test
    # recordings then go to `test-phrasings`. None: the test split is built like the others.
    fixed_test: Path | None = None


@dataclass(frozen=True)
class RecordingPlan:
    id: str
    index: int
    split: str
    seconds: float  # the recording runs at least this long


@dataclass
class CorpusSummary:
    root: str
    seed: int
    hours: dict[str, float]
    speaking_hours: dict[str, float]
    recordings: dict[str, int]
    class_counts: dict[str, dict[str, int]]
    build_seconds: float
    source: str
    licence: str = LICENCE
    held_out: dict[str, object] = field(default_factory=dict)
    voices: dict[str, int] = field(default_factory=dict)  # recordings a voice
    skeleton: dict[str, list] = field(default_factory=dict)
    fps: int = FPS
    audio_rate: int = AUDIO_RATE


def plan_recordings(config: CorpusConfig) -> list[RecordingPlan]:
    """Recordings with their split and least length, until they add up to `config.hours`."""
    rng = np.random.default_rng([config.seed, 1 << 20])  # apart from every recording's stream
    plans, total = [], 0.0
    while total < config.hours * 3600:
        index = len(plans)
        seconds = float(rng.uniform(*config.recording_seconds))
        split = _SPLIT_PATTERN[index % len(_SPLIT_PATTERN)]
        if split == "test" and config.fixed_test is not None:  # the copied test split keeps its own ids
            plans.append(RecordingPlan(id=f"phrasings_{index:04d}", index=index, split=PHRASINGS_SPLIT,
                                       seconds=seconds))
        else:
            plans.append(RecordingPlan(id=f"demo_{index:04d}", index=index, split=split, seconds=seconds))
        total += seconds
    return plans


def build_corpus(config: CorpusConfig, progress: bool = True) -> CorpusSummary:
    """Write the corpus under `config.out` and return its summary (also in corpus.json)."""
    began = time.perf_counter()
    Speaker.check(config.voices + config.held_out_voices)
    fixed = _fixed_test(config) if config.fixed_test is not None else []
    library = load_clips(config.source, max_take=config.max_take)
    plans = plan_recordings(config)
    for split in {plan.split for plan in plans} | ({"test"} if fixed else set()):
        (config.out / split).mkdir(parents=True, exist_ok=True)
    bar = tqdm(total=len(plans), desc="corpus", unit="rec", disable=not progress)
    if config.workers > 1:
        # fork shares the loaded clips; imap keeps the plans' order, so the output is the same
        context = multiprocessing.get_context("fork")
        with context.Pool(config.workers, initializer=_init_worker, initargs=(library, config)) as pool:
            records = []
            for record in pool.imap(_build_in_worker, plans):
                records.append(record)
                bar.update()
    else:
        builder = RecordingBuilder(library, config)
        records = []
        for plan in plans:
            records.append(builder.build(plan))
            bar.update()
    bar.close()
    records += _copy_fixed_test(config, fixed)
    summary = _summarise(config, library, records, time.perf_counter() - began)
    labels = {"recordings": [{k: v for k, v in r.items() if k != "gestures"} for r in records],
              "gestures": [g for r in records for g in r["gestures"]]}
    (config.out / LABELS_FILE).write_text(json.dumps(labels, indent=1) + "\n")
    (config.out / "corpus.json").write_text(json.dumps(asdict(summary), indent=1) + "\n")
    return summary


class RecordingBuilder:
    """Builds one recording at a time: speech first, then the motion that goes with it."""

    def __init__(self, library: ClipLibrary, config: CorpusConfig) -> None:
        self.library, self.config = library, config
        self.speaker = Speaker()
        self.classes = [name for name in lexicon.GESTURE_CLASSES if library.of_class(name)]
        self.idle_clips = [clip for clip in library.clips if clip.hands_down]
        if not self.idle_clips:
            raise ValueError("no clip has a calm, arms-down rest pose to make the idle base from")
        names = list(library.skeleton.names)
        self.beat_axes = {joint: beats.flexion_axes([c.motion.rotations[:, names.index(joint)] for c in library.clips],
                                                    [c.motion.rotations[c.rest_frame, names.index(joint)]
                                                     for c in library.clips])
                          for pair in beats.BEAT_JOINTS for joint in pair if joint in names}

    def build(self, plan: RecordingPlan) -> dict:
        """Write <out>/<split>/<id>.wav, .bvh, .tsv; return its labels (recording and gestures)."""
        config = self.config
        rng = np.random.default_rng([config.seed, plan.index])
        training = plan.split == "train"
        held_voice = not training and rng.random() < config.held_out_probability and bool(config.held_out_voices)
        voice = Voice(name=_pick(rng, config.held_out_voices) if held_voice else _pick_voice(rng, config),
                      rate=int(rng.integers(config.rate_wpm[0], config.rate_wpm[1] + 1)),
                      pitch=int(rng.integers(config.pitch[0], config.pitch[1] + 1)))
        applied = APPLIES[engine_of(voice.name)]
        styles = [s for s in self.library.styles if s not in config.held_out_styles]
        held_styles = [s for s in self.library.styles if s in config.held_out_styles]
        held_style = not training and bool(held_styles) and rng.random() < config.held_out_probability
        style = _pick(rng, held_styles if held_style else styles)

        words, gestures, pieces = [], [], []
        t = float(rng.uniform(0.5, 2.0))
        free = 0.0  # a new gesture may start from here: gestures never overlap
        while t < plan.seconds:
            sentences, gesture_at = self._utterance_sentences(rng, training)
            text, phrase_chars = _join(sentences, gesture_at)
            utterance = self.speaker.synthesize(text, voice, AUDIO_RATE, seed=int(rng.integers(2**31)))
            placed = None
            if gesture_at is not None:
                placed = self._choose_gesture(rng, sentences[gesture_at], utterance, phrase_chars, style, training)
                t = max(t, free - placed["clip_offset"])
                free = t + placed["clip_offset"] + placed["seconds"] + config.fade_seconds
            pieces.append((t, utterance, beats.draw_beat_style(rng) if config.beats else None))
            words += [Word(w.word, t + w.start, t + w.end) for w in utterance.words]
            if placed is not None:
                gestures.append(_gesture_label(plan, placed, t))
            long_gap = rng.random() < config.long_gap_probability
            t += utterance.seconds + float(rng.uniform(*(config.long_gap_seconds if long_gap else config.gap_seconds)))
        hop = AUDIO_RATE // FPS
        num_frames = int(np.ceil(max(t, free) * FPS))
        audio = np.zeros(num_frames * hop, dtype=np.float32)
        for start, utterance, _ in pieces:
            first = int(round(start * AUDIO_RATE))
            audio[first:first + len(utterance.audio)] = utterance.audio
        motion, idle_clip = self._motion(rng, style, num_frames, words, gestures, pieces)

        folder = self.config.out / plan.split
        sf.write(folder / f"{plan.id}.wav", audio, AUDIO_RATE, subtype="PCM_16")
        write_words_tsv(words, folder / f"{plan.id}.tsv")
        skeleton, motion = root_at_first_child(self.library.skeleton, motion)
        write_bvh(BVH.from_rotations(skeleton, motion.rotations, motion.translations[:, 0], FPS,
                                     motion.translations), folder / f"{plan.id}.bvh")
        return {
            "id": plan.id, "split": plan.split, "seconds": num_frames / FPS, "frames": num_frames,
            "speaking_seconds": round(sum(u.seconds for _, u, _ in pieces), 3),
            "voice": voice.name, "engine": engine_of(voice.name),
            "rate_wpm": voice.rate if "rate" in applied else None,
            "pitch": voice.pitch if "pitch" in applied else None, "held_out_voice": held_voice,
            "style": style, "held_out_style": held_style, "idle_clip": idle_clip, "words": len(words),
            "gestures": gestures,
        }

    def _utterance_sentences(self, rng: np.random.Generator,
                             training: bool) -> tuple[list[lexicon.Sentence], int | None]:
        """The sentences of one utterance, and which of them holds a gesture phrase (or None)."""
        config = self.config
        short = rng.random() < config.short_probability
        count = 1 if short else int(rng.integers(2, 4))
        gesture_at = int(rng.integers(count)) if rng.random() < config.gesture_probability else None
        sentences = []
        for i in range(count):
            if i == gesture_at:
                gesture = _pick(rng, self.classes)
                held = not training and rng.random() < config.held_out_probability
                phrase = _pick(rng, lexicon.phrases_for(gesture, held_out=held))
                held_context = not training and rng.random() < config.held_out_probability
                # a short utterance is the phrase by itself
                sentences.append(lexicon.gesture_sentence(rng, gesture, phrase, alone=short,
                                                          held_out_context=held_context))
            else:
                sentences.append(lexicon.short_neutral_sentence(rng) if short else lexicon.neutral_sentence(rng))
        return sentences, gesture_at

    def _choose_gesture(self, rng: np.random.Generator, sentence: lexicon.Sentence, utterance: Utterance,
                        phrase_chars: tuple[int, int], style: str, training: bool) -> dict:
        """A clip for the sentence's gesture, timed against its phrase in the utterance."""
        spoken = [w for w in utterance.words if phrase_chars[0] <= w.char_start < phrase_chars[1]]
        clips = self.library.of_class(sentence.gesture)
        allowed = [c for c in clips if not (training and c.style in self.config.held_out_styles)] or clips
        same_style = [c for c in allowed if c.style == style]
        clip: GestureClip = _pick(rng, same_style or allowed)
        lag = float(rng.uniform(*self.config.lag_seconds))
        phrase_start, phrase_end = spoken[0].start, spoken[-1].end
        offset = phrase_start + lag - clip.stroke[0] / FPS  # relative to the utterance: the stroke lands on the phrase
        return {"clip": clip, "sentence": sentence, "lag": lag, "phrase": (phrase_start, phrase_end),
                "clip_offset": offset, "seconds": self._gesture_seconds(clip, offset, utterance.words[-1].end)}

    def _gesture_seconds(self, clip: GestureClip, offset: float, utterance_end: float) -> float:
        """How much of the clip plays: until shortly after the utterance ends, at least
        `least_stroke_seconds` into its stroke, at most the whole take."""
        config = self.config
        if config.end_after_utterance_seconds is None:
            return clip.seconds
        end = max(utterance_end + config.end_after_utterance_seconds,
                  offset + clip.stroke[0] / FPS + config.least_stroke_seconds)
        return min(clip.seconds, end - offset)

    def _motion(self, rng: np.random.Generator, style: str, num_frames: int, words: list[Word],
                gestures: list[dict], pieces: list[tuple[float, Utterance, beats.BeatStyle | None]]
                ) -> tuple[Motion, str]:
        """The idle base of the recording's style, beats on each utterance's stressed syllables, and
        each gesture crossfaded in over them."""
        in_style = [c for c in self.idle_clips if c.style == style]
        idle_clip: GestureClip = _pick(rng, in_style or self.idle_clips)
        rest = idle_clip.motion.slice(idle_clip.rest_frame, idle_clip.rest_frame + 1)
        speaking = _speaking_envelope(words, num_frames)
        rotations, offset = idle_motion(rest.rotations[0], list(self.library.skeleton.names), num_frames, FPS,
                                        rng, speaking)
        names = list(self.library.skeleton.names)
        for start, utterance, beat_style in pieces:
            if beat_style is None:
                continue
            times = start + beats.stress_times(utterance.audio, AUDIO_RATE, utterance.words)
            pulse = beats.beat_angles(times, num_frames, FPS, rng)
            rotations = beats.add_beats(rotations, names, self.beat_axes, pulse, beat_style)
        translations = np.repeat(rest.translations, num_frames, axis=0)
        translations[:, 0] += offset
        motion = Motion(rotations, translations)
        fade = int(round(self.config.fade_seconds * FPS))
        retract = int(round(self.config.retract_seconds * FPS))
        clips = {clip.name: clip for clip in self.library.clips}
        for gesture in gestures:
            clip = clips[gesture["clip"]]
            start = int(round(gesture["clip_start"] * FPS))
            played = int(round((gesture["clip_end"] - gesture["clip_start"]) * FPS))
            cut = played < clip.motion.num_frames
            motion = crossfade(motion, clip.motion.slice(0, played), start, fade, retract if cut else fade)
        return motion, idle_clip.name


def _speaking_envelope(words: list[Word], num_frames: int) -> np.ndarray:
    """[F] in 0..1: 1 while words are spoken, eased in and out over half a second."""
    active = np.zeros(num_frames)
    for word in words:
        active[int(word.start * FPS):int(np.ceil(word.end * FPS))] = 1.0
    width = FPS // 2
    return np.convolve(active, np.ones(width) / width, mode="same")


def _gesture_label(plan: RecordingPlan, placed: dict, utterance_start: float) -> dict:
    clip: GestureClip = placed["clip"]
    sentence: lexicon.Sentence = placed["sentence"]
    clip_start = utterance_start + placed["clip_offset"]
    clip_end = clip_start + placed["seconds"]
    return {
        "recording": plan.id, "split": plan.split, "class": sentence.gesture, "phrase": sentence.phrase,
        "held_out": lexicon.is_held_out(sentence.phrase, sentence.gesture),
        "family": lexicon.family_of(sentence.gesture, sentence.phrase).name, "context": sentence.context,
        "held_out_context": sentence.context is not None and lexicon.is_held_out_context(sentence.context),
        "phrase_start": round(utterance_start + placed["phrase"][0], 3),
        "phrase_end": round(utterance_start + placed["phrase"][1], 3),
        "stroke_start": round(clip_start + clip.stroke[0] / FPS, 3),
        "stroke_end": round(min(clip_start + clip.stroke[1] / FPS, clip_end), 3),
        "lag": round(placed["lag"], 3), "clip": clip.name, "clip_style": clip.style,
        "clip_start": round(clip_start, 3), "clip_end": round(clip_end, 3),
    }


def _join(sentences: list[lexicon.Sentence], gesture_at: int | None) -> tuple[str, tuple[int, int] | None]:
    """The utterance's text, and its gesture phrase's characters in it."""
    text, chars = "", None
    for i, sentence in enumerate(sentences):
        if text:
            text += " "
        if i == gesture_at:
            chars = (len(text) + sentence.phrase_chars[0], len(text) + sentence.phrase_chars[1])
        text += sentence.text
    return text, chars


def _summarise(config: CorpusConfig, library: ClipLibrary, records: list[dict], seconds: float) -> CorpusSummary:
    hours = {s: round(sum(r["seconds"] for r in records if r["split"] == s) / 3600, 4) for s in SPLITS}
    speaking = {s: round(sum(r["speaking_seconds"] for r in records if r["split"] == s) / 3600, 4) for s in SPLITS}
    counts = {s: dict(sorted(Counter(g["class"] for r in records if r["split"] == s for g in r["gestures"]).items()))
              for s in SPLITS}
    return CorpusSummary(
        root=str(config.out), seed=config.seed, hours=hours, speaking_hours=speaking,
        recordings={s: sum(r["split"] == s for r in records) for s in SPLITS}, class_counts=counts,
        build_seconds=round(seconds, 1), source=str(config.source),
        held_out={"families": {c: [f.name for f in lexicon.FAMILIES[c] if f.held_out] for c in lexicon.GESTURE_CLASSES},
                  "phrases": {c: list(lexicon.phrases_for(c, held_out=True)) for c in lexicon.GESTURE_CLASSES},
                  "contexts": {c: list(lexicon.contexts_for(c, held_out=True)) for c in lexicon.GESTURE_CLASSES},
                  "voices": list(config.held_out_voices), "styles": list(config.held_out_styles),
                  "fixed_test": None if config.fixed_test is None else str(config.fixed_test)},
        voices=dict(sorted(Counter(r["voice"] for r in records).items())),
        skeleton={"joints": list(library.skeleton.names), "parents": library.skeleton.parents.tolist()},
    )


def _pick(rng: np.random.Generator, options):
    return options[int(rng.integers(len(options)))]


def _pick_voice(rng: np.random.Generator, config: CorpusConfig) -> str:
    """A training voice: its engine by `engine_shares` (among the engines `voices` has), then one of
    that engine's voices."""
    engines = sorted({engine_of(v) for v in config.voices})
    shares = np.array([config.engine_shares.get(e, 0.0) for e in engines])
    if shares.sum() <= 0:
        raise ValueError(f"engine_shares {config.engine_shares} give none of the voices' engines ({engines}) a share")
    engine = engines[int(rng.choice(len(engines), p=shares / shares.sum()))]
    return _pick(rng, [v for v in config.voices if engine_of(v) == engine])


def _fixed_test(config: CorpusConfig) -> list[dict]:
    """The test recordings of `config.fixed_test` with their gestures, checked against this
    corpus: a benchmark's held-out phrasings, voices and styles must stay out of training here."""
    source = Path(config.fixed_test)
    try:
        labels = json.loads((source / LABELS_FILE).read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise ValueError(f"--fixed-test {source}: not a demo corpus with {LABELS_FILE} ({error})") from None
    records = [dict(r, gestures=[g for g in labels["gestures"] if g["recording"] == r["id"]])
               for r in labels["recordings"] if r["split"] == "test"]
    if not records:
        raise ValueError(f"--fixed-test {source}: its {LABELS_FILE} names no test recordings")
    for record in records:
        if record["held_out_voice"] and record["voice"] in config.voices:
            raise ValueError(f"--fixed-test: {record['id']}'s held-out voice {record['voice']} is a training voice here")
        if record["held_out_style"] and record["style"] not in config.held_out_styles:
            raise ValueError(f"--fixed-test: {record['id']}'s style {record['style']} is not held out here")
        for g in record["gestures"]:
            if g["phrase"] not in lexicon.PHRASES.get(g["class"], ()) or \
                    lexicon.is_held_out(g["phrase"], g["class"]) != g["held_out"]:
                raise ValueError(f"--fixed-test: {g['class']} phrase {g['phrase']!r} (held out: {g['held_out']}) "
                                 f"is not a phrasing of the same standing in this lexicon")
        for suffix in (".wav", ".bvh", ".tsv"):
            if not (source / "test" / f"{record['id']}{suffix}").is_file():
                raise ValueError(f"--fixed-test: {source / 'test' / (record['id'] + suffix)} is missing")
    return records


def _copy_fixed_test(config: CorpusConfig, records: list[dict]) -> list[dict]:
    """Copy the fixed test recordings' files byte for byte; their labels as they were."""
    for record in records:
        for suffix in (".wav", ".bvh", ".tsv"):
            shutil.copyfile(Path(config.fixed_test) / "test" / f"{record['id']}{suffix}",
                            config.out / "test" / f"{record['id']}{suffix}")
    return records


_worker: RecordingBuilder | None = None


def _init_worker(library: ClipLibrary, config: CorpusConfig) -> None:
    global _worker  # one espeak engine per process: the library keeps global state
    _worker = RecordingBuilder(library, config)


def _build_in_worker(plan: RecordingPlan) -> dict:
    return _worker.build(plan)


def root_at_first_child(skeleton: Skeleton, motion: Motion) -> tuple[Skeleton, Motion]:
    """Fold the Bandai clips' `joint_Root` (at the world origin, 4.5 m from the body) into its one
    child, Hips, and drop it. Left in, its rotation (which turns each clip to face forward) would
    be a model output whose smallest error swings the whole body through a 4.5 m lever arm."""
    (child,) = skeleton.children(0)
    rotations, translations = motion.rotations.copy(), motion.translations.copy()
    root_r, root_t = motion.rotations[:, 0], motion.translations[:, 0]  # position channels replace offsets
    rotations[:, child] = root_r @ motion.rotations[:, child]
    translations[:, child] = root_t + np.einsum("fij,fj->fi", root_r, motion.translations[:, child])
    kept = [name for j, name in enumerate(skeleton.names) if j != 0]
    return sub_skeleton(skeleton, kept), Motion(rotations[:, 1:], translations[:, 1:])
