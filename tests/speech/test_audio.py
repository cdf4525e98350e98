"""decode_audio and decode_pcm: every container and raw PCM from bytes, mixdown, resampling, and
each way audio can be bad."""
from __future__ import annotations

import io

import numpy as np
import pytest
import soundfile as sf

from bodyformer.speech.audio import AudioError, decode_audio, decode_pcm


@pytest.mark.parametrize("name", ["speech_16k.wav", "speech_22k.wav", "speech_16k.flac", "speech_16k.mp3",
                                  "speech_22k_stereo.ogg"])
def test_decodes_each_format_to_mono_at_the_model_rate(name, speech_dir, speech_seconds, speech_16k):
    audio = decode_audio((speech_dir / name).read_bytes(), 16_000)
    assert audio.dtype == np.float32 and audio.ndim == 1
    assert abs(len(audio) / 16_000 - speech_seconds) < 0.01
    if name != "speech_16k.mp3":  # MP3's encoder delay shifts the signal
        # the stereo OGG's right channel is at half level: the mono mix is 0.75 of the original
        gain = 0.75 if "stereo" in name else 1.0
        reference = gain * speech_16k[:len(audio)]
        error = np.sqrt(np.mean((audio[:len(reference)] - reference) ** 2) / np.mean(reference ** 2))
        assert error < (0.2 if name.endswith(".ogg") else 0.02)


def test_resamples_to_another_rate(speech_dir, speech_seconds):
    audio = decode_audio((speech_dir / "speech_16k.wav").read_bytes(), 24_000)
    assert abs(len(audio) - speech_seconds * 24_000) <= 1


@pytest.mark.parametrize("data, reason", [
    (b"", "empty"),
    (b"hello, this is text renamed to speech.wav\n" * 20, "could not be decoded"),
    # the start of an MP4 (ftyp box) renamed .wav
    (b"\x00\x00\x00\x20ftypisom\x00\x00\x02\x00isomiso2avc1mp41" + bytes(2000), "could not be decoded"),
])
def test_rejects_non_audio(data, reason):
    with pytest.raises(AudioError, match=reason):
        decode_audio(data, 16_000)


@pytest.mark.parametrize("name", ["speech_16k.wav", "speech_16k.flac", "speech_16k.mp3", "speech_22k_stereo.ogg"])
def test_rejects_truncated_audio(name, speech_dir):
    data = (speech_dir / name).read_bytes()
    with pytest.raises(AudioError, match="truncated|could not be decoded|no samples"):
        decode_audio(data[:len(data) // 2], 16_000)


def test_rejects_a_header_without_samples(speech_dir):
    with pytest.raises(AudioError):
        decode_audio((speech_dir / "speech_16k.wav").read_bytes()[:44], 16_000)


def test_rejects_audio_over_the_limit(speech_dir):
    with pytest.raises(AudioError, match=r"audio is 5\.9 s long; the limit is 5 s"):
        decode_audio((speech_dir / "speech_16k.flac").read_bytes(), 16_000, max_seconds=5)
    assert len(decode_audio((speech_dir / "speech_16k.flac").read_bytes(), 16_000, max_seconds=6))


def test_rejects_non_finite_samples():
    buffer = io.BytesIO()
    sf.write(buffer, np.array([0.0, np.nan, 0.1], np.float32), 16_000, format="WAV", subtype="FLOAT")
    with pytest.raises(AudioError, match="NaN"):
        decode_audio(buffer.getvalue(), 16_000)


@pytest.mark.parametrize("encoding", ["pcm_s16le", "pcm_f32le"])
def test_decodes_raw_pcm_like_the_wav(encoding, speech_dir, speech_16k):
    wav = decode_audio((speech_dir / "speech_16k.wav").read_bytes(), 24_000)
    raw = np.round(speech_16k * 32768).astype("<i2") if encoding == "pcm_s16le" else speech_16k.astype("<f4")
    audio = decode_pcm(raw.tobytes(), encoding, 16_000, 24_000)
    assert audio.dtype == np.float32 and len(audio) == len(wav)
    np.testing.assert_allclose(audio, wav, atol=1e-6)  # the WAV is 16-bit: the same samples


@pytest.mark.parametrize("data, encoding, reason", [
    (bytes(3), "pcm_s16le", "whole number of 2-byte samples; got 3 bytes"),
    (np.array([0.0, np.inf], "<f4").tobytes(), "pcm_f32le", "NaN or infinite"),
    (bytes(2 * 16_000 * 6), "pcm_s16le", r"audio is 6\.0 s long; the limit is 5 s"),
])
def test_rejects_bad_raw_pcm(data, encoding, reason):
    with pytest.raises(AudioError, match=reason):
        decode_pcm(data, encoding, 16_000, 16_000, max_seconds=5)
