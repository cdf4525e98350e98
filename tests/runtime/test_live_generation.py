"""Live generation: speech fed as it arrives gives every frame once, after its lookahead, without
seams; fed everything first it gives what a whole clip gives."""
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf
from scipy.signal import resample_poly

from bodyformer.constants import MODE_LS, MODE_SS
from bodyformer.nn.config import TINY
from bodyformer.runtime.decoding import decoding_window_starts
from bodyformer.runtime.manifest import ModelFileError, ModelManifest
from bodyformer.runtime.model import GestureModel
from bodyformer.speech.streaming import StreamingResampler, StreamingSpeech
from bodyformer.speech.words import Word, WordTimingError
from modelkit import export_random_model
from motionchecks import assert_joins_without_seams

SPEECH = Path(__file__).parents[1] / "fixtures" / "speech"
CHUNK_SECONDS = 0.1


@pytest.fixture(scope="module")
def speech():
    audio, rate = sf.read(SPEECH / "speech_16k.wav", dtype="float32")
    words = [Word(w["word"], w["start"], w["end"]) for w in json.loads((SPEECH / "words_whisper.json").read_text())]
    return audio, rate, words


@pytest.fixture(scope="module")
def one_window_model(tmp_path_factory):
    """A window longer than the speech fixture: features of a range are then the whole clip's."""
    directory = tmp_path_factory.mktemp("store") / "random" / "1"
    export_random_model(directory, TINY.with_(window=160))
    model = GestureModel(directory)
    model.load()
    return model


def stream(model, audio, rate, words, lookahead=0.5, num_samples=1, seed=3, chunk_frames=4):
    """Feed 100 ms chunks, each word once its end has arrived; the chunks out, with the samples
    that had arrived when each came out."""
    live = model.live(rate, num_samples, seed, 1.0, lookahead, chunk_frames)
    pending, out = list(words or []), []
    step = int(CHUNK_SECONDS * rate)
    for i in range(0, len(audio), step):
        live.add_audio(audio[i:i + step])
        while pending and pending[0].end <= (i + step) / rate:
            live.add_word(pending.pop(0))
        out += [(chunk, live.speech.samples, False) for chunk in live.advance()]
    live.end()
    out += [(chunk, live.speech.samples, True) for chunk in live.advance()]
    assert live.done
    return out


@pytest.mark.parametrize("with_words", [True, False])
def test_fed_everything_first_it_makes_the_whole_clip_motion(one_window_model, speech, with_words):
    audio, rate, words = speech
    model = one_window_model
    live = model.live(rate, 2, 7, 1.0, 0.5, 5)
    live.add_audio(audio)
    for word in words if with_words else []:
        live.add_word(word)
    live.end()
    chunks = list(live.advance())
    streamed = np.concatenate([c.rotations for c in chunks], axis=1)
    features = model.features(audio, words if with_words else None)
    whole = model.generate(features, 2, 7).rotations
    assert streamed.tobytes() == whole.tobytes()
    assert sum((c.mode_names() for c in chunks), []) == features.mode_names()


def test_each_frame_carries_the_mode_it_was_decoded_with(model, speech):
    """Words sent once spoken: the long utterance's first frames go out before its words span 2 s
    (not LS), its last ones after (LS), though the whole clip's modes make all of it LS."""
    audio, rate, words = speech
    whole = model.features(audio, words)
    long_utterance = np.flatnonzero(whole.mode == MODE_LS)
    modes = sum((chunk.mode_names() for chunk, _, _ in stream(model, audio, rate, words)), [])
    assert len(modes) == len(whole.mode)
    assert modes[long_utterance[0]] != "LS" and modes[long_utterance[-1]] == "LS"


def test_words_sent_ahead_of_their_audio_give_the_whole_clip_modes(one_window_model, speech):
    """A TTS engine knows its words before it plays them: sent first, they give every frame that has
    arrived the mode the whole clip gives it; sent once spoken, a long utterance is SS until its
    words span 2 s."""
    audio, rate, words = speech
    model = one_window_model
    whole = model.features(audio, words)
    first_ls = int(np.flatnonzero(whole.mode == MODE_LS)[0])
    heard = int(3.5 * rate)  # the long utterance (2.3 to 5.4 s) has begun; 1.1 s of it has been spoken
    for ahead in (True, False):
        live = StreamingSpeech(model.featurizer, rate)
        live.add_audio(audio[:heard])
        for word in words if ahead else [w for w in words if w.end <= heard / rate]:
            live.add_word(word)
        frames = live.available_frames
        mode = live.features(0, frames).mode
        if ahead:
            assert np.array_equal(mode, whole.mode[:frames])
        else:
            assert mode[first_ls] == MODE_SS and first_ls < frames


@pytest.mark.parametrize("lookahead", [0.25, 1.0])
def test_every_frame_comes_once_after_its_lookahead(model, speech, lookahead):
    audio, rate, words = speech
    out = stream(model, audio, rate, words, lookahead)
    starts = [chunk.start_frame for chunk, _, _ in out]
    lengths = [chunk.rotations.shape[1] for chunk, _, _ in out]
    assert starts == list(np.cumsum([0] + lengths[:-1]))
    assert sum(lengths) == -(-len(audio) * 20 // rate)
    assert max(lengths) <= 4
    fps, hop = 20, rate // 20
    for chunk, samples, ended in out:
        last = chunk.start_frame + chunk.rotations.shape[1] - 1
        if not ended:  # the frame's own audio and its lookahead had arrived
            assert samples >= (last + 1 + round(lookahead * fps)) * hop
    # and no later than the chunk that completed its lookahead (a window's end too: no crossfade to wait for)
    late = [c for c, samples, ended in out if not ended and
            samples > (c.start_frame + c.rotations.shape[1] + round(lookahead * fps)) * hop + int(CHUNK_SECONDS * rate)]
    assert not late


def test_streamed_long_speech_joins_windows_without_a_seam(model, speech):
    audio, rate, words = speech
    long_audio = np.tile(audio, 3)
    seconds = len(audio) / rate
    long_words = [Word(w.word, w.start + k * seconds, w.end + k * seconds) for k in range(3) for w in words]
    rotations = np.concatenate([c.rotations for c, _, _ in stream(model, long_audio, rate, long_words,
                                                                  num_samples=4)], axis=1)
    m = model.manifest
    starts = decoding_window_starts(rotations.shape[1], m.window_frames, m.seed_frames)[1:]
    assert len(starts) >= 5
    # a live hand-over: the overlap, teacher-forced, then the take-over's jump fading out
    assert_joins_without_seams(rotations, starts, m.seed_frames + m.seed_frames // 2)


def test_other_rates_are_resampled_as_they_arrive(model):
    audio, rate = sf.read(SPEECH / "speech_22k.wav", dtype="float32")
    out = stream(model, audio, rate, None)
    assert sum(c.rotations.shape[1] for c, _, _ in out) == -(-len(audio) * 20 // rate)


@pytest.mark.parametrize("source_rate", [22050, 44100, 48000, 8000])
def test_streaming_resampler_matches_resampling_at_once(source_rate):
    audio = np.random.default_rng(0).standard_normal(source_rate).astype(np.float32)
    resampler = StreamingResampler(source_rate, 16000)
    pieces, position = [], 0
    for size in np.random.default_rng(1).integers(1, 3000, 200):
        pieces.append(resampler.push(audio[position:position + size]))
        position += size
        if position >= len(audio):
            break
    pieces.append(resampler.finish())
    whole = resample_poly(audio, *(np.array([16000, source_rate]) // np.gcd(16000, source_rate)))
    streamed = np.concatenate(pieces)
    assert len(streamed) == len(whole)
    np.testing.assert_allclose(streamed, whole, atol=1e-5)


def test_words_must_come_in_time_order(model):
    live = model.live(16000)
    live.add_word(Word("hello", 0.5, 0.9))
    with pytest.raises(WordTimingError) as error:
        live.add_word(Word("there", 0.2, 0.4))
    assert error.value.index == 1
    with pytest.raises(WordTimingError):
        live.add_word(Word("again", 1.2, 1.1))
    live.close()  # abandoned: its rows go back to the step engine


def test_a_level_normalised_model_hears_the_same_live_and_whole(tmp_path, speech):
    """The manifest names the front-end, and a live stream goes through it as a whole clip does."""
    audio, rate, words = speech
    directory = tmp_path / "store" / "levelled" / "1"
    export_random_model(directory, TINY.with_(window=160), name="levelled", speech_front_end="level-normalised")
    model = GestureModel(directory)
    model.load()
    assert model.manifest.speech_front_end == model.featurizer.front_end == "level-normalised"
    features = model.features(audio, words)
    assert not np.array_equal(features.features[:, :27], model.features(audio * 0.1, words).features[:, :27])
    assert np.abs(features.features[:, :27] - model.features(audio * 0.1, words).features[:, :27]).mean() < 0.5
    live = model.live(rate, 2, 7, 1.0, 0.5, 5)
    for start in range(0, len(audio), rate // 10):
        live.add_audio(audio[start:start + rate // 10])
    for word in words:
        live.add_word(word)
    live.end()
    streamed = np.concatenate([c.rotations for c in live.advance()], axis=1)
    assert streamed.tobytes() == model.generate(features, 2, 7).rotations.tobytes()


def test_manifests_name_a_known_front_end_or_none(model_dir, tmp_path):
    copy = tmp_path / "random" / "1"
    shutil.copytree(model_dir, copy)
    values = json.loads((copy / "model.json").read_text())
    (copy / "model.json").write_text(json.dumps({k: v for k, v in values.items() if k != "speech_front_end"}))
    assert ModelManifest.load(copy).speech_front_end == "log-mel"  # what models before it heard
    (copy / "model.json").write_text(json.dumps({**values, "speech_front_end": "loud"}))
    with pytest.raises(ModelFileError, match="speech_front_end 'loud'"):
        ModelManifest.load(copy)


def long_speech(speech, copies=4):
    """The fixture laid end to end: several windows of the random model, and many utterances."""
    audio, rate, words = speech
    seconds = len(audio) / rate
    return (np.tile(audio, copies), rate,
            [Word(w.word, w.start + k * seconds, w.end + k * seconds) for k in range(copies) for w in words])


class _RecordedEncoder:
    """The model's encoder session, noting how many frames each run heard."""

    def __init__(self, session) -> None:
        self._session, self.frames = session, []

    def run(self, names, feeds):
        self.frames.append(feeds["speech"].shape[1])
        return self._session.run(names, feeds)


def streamed(model, audio, rate, words, **kwargs) -> np.ndarray:
    return np.concatenate([chunk.rotations for chunk, _, _ in stream(model, audio, rate, words, **kwargs)], axis=1)


def test_an_encoder_context_of_the_whole_window_is_todays_decoding(model_dir, speech):
    """A model whose manifest has no encoder context decodes live in its own windows, as it always did,
    and a context of the whole window changes nothing."""
    audio, rate, words = long_speech(speech)
    plain, whole = GestureModel(model_dir), GestureModel(model_dir, encoder_context_frames=32)
    for model in (plain, whole):
        model.load()
    assert plain.encoder_context_frames is None
    assert "encoder_context_frames" not in plain.manifest.to_dict()  # manifests are written as before
    assert streamed(plain, audio, rate, words, num_samples=2).tobytes() == \
        streamed(whole, audio, rate, words, num_samples=2).tobytes()


def test_with_an_encoder_context_a_chunk_encodes_a_bounded_window(model_dir, speech):
    audio, rate, words = long_speech(speech)
    model = GestureModel(model_dir, encoder_context_frames=16)
    model.load()
    recorded = model._encoder = _RecordedEncoder(model._encoder)
    rotations = streamed(model, audio, rate, words, num_samples=2)
    assert max(recorded.frames) == 16
    assert rotations.shape[1] == -(-len(audio) * 20 // rate)
    assert streamed(model, audio, rate, words, num_samples=2).tobytes() == rotations.tobytes()
    assert len(decoding_window_starts(rotations.shape[1], 16, model.manifest.seed_frames)) > 10


def test_an_encoder_context_outside_the_window_is_refused(model_dir, tmp_path):
    for wrong in (8, 33):  # the seed frames (a window must move on), more than the model's window
        with pytest.raises(ValueError, match=f"encoder context of {wrong} frames"):
            GestureModel(model_dir, encoder_context_frames=wrong)
    copy = tmp_path / "random" / "1"
    shutil.copytree(model_dir, copy)
    values = json.loads((copy / "model.json").read_text())
    (copy / "model.json").write_text(json.dumps({**values, "encoder_context_frames": 12}))
    assert GestureModel(copy).encoder_context_frames == 12
    assert GestureModel(copy, encoder_context_frames=20).encoder_context_frames == 20
    for wrong in (8, 33, 12.5, "12"):
        (copy / "model.json").write_text(json.dumps({**values, "encoder_context_frames": wrong}))
        with pytest.raises(ModelFileError, match="encoder_context_frames"):
            ModelManifest.load(copy)


def test_a_long_streams_modes_are_the_whole_clips_as_its_ranges_move_on(model, speech):
    """The utterances a range has passed are left out of its modes' sums, which leaves the modes
    of every range those of all the words at once."""
    audio, rate, words = long_speech(speech, copies=6)
    live = StreamingSpeech(model.featurizer, rate)
    live.add_audio(audio)
    for word in words:
        live.add_word(word)
    whole = model.features(audio, words)
    for start in range(0, live.available_frames - 20, 7):
        ranged = live.features(start, start + 20)
        assert np.array_equal(ranged.mode, whole.mode[start:start + 20])
        assert np.array_equal(ranged.mode_time, whole.mode_time[start:start + 20])


def test_a_stream_that_fell_behind_skips_to_the_present(model, speech):
    """Audio that piled up while the stream was busy is skipped, not decoded: the stream goes on from
    the frame the audio allows less its lookahead, and counts the frames it skipped."""
    audio, rate, _ = long_speech(speech)
    hop, lookahead = rate // 20, 10
    live = model.live(rate, 2, 7, 1.0, 0.5, 4)
    live.add_audio(audio[:2 * rate])
    sent = sum(c.rotations.shape[1] for c in live.advance())
    assert sent == 2 * 20 - lookahead
    live.add_audio(audio[2 * rate:6 * rate])  # 4 s that arrived while it was busy
    present = 6 * rate // hop - lookahead
    assert live.skip_to_present() == present - sent == live.frames_skipped
    assert live.skip_to_present() == 0  # already there
    live.add_audio(audio[6 * rate:])
    live.end()
    chunks = list(live.advance())
    assert chunks[0].start_frame == present and live.done
    starts = [c.start_frame for c in chunks]
    assert starts == list(present + np.cumsum([0] + [c.rotations.shape[1] for c in chunks[:-1]]))
    assert starts[-1] + chunks[-1].rotations.shape[1] == -(-len(audio) // hop) == live.frames_sent
