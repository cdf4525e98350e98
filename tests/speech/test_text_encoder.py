"""TextEncoder: torch parity of the exported graph, contextual word vectors, edge cases."""

from pathlib import Path

import numpy as np
import pytest

from bodyformer.speech.text_encoder import TextEncoder

ROOT = Path(__file__).resolve().parents[2]
ENCODER_DIR = ROOT / "model_store" / "text-encoders" / "all-minilm-l6-v2"
SENTENCES = [
    "Hello, and welcome to the show.".split(),
    "Go this way, then turn left at the riverbank.".split(),
    "I deposited the money at the bank yesterday!".split(),
]


@pytest.fixture(scope="module")
def encoder() -> TextEncoder:
    return TextEncoder.load(ENCODER_DIR)


def cosine(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return (a * b).sum(-1) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))


@pytest.mark.slow
def test_onnx_matches_torch(encoder):
    import torch

    from bodyformer.export.text_encoder import load_source_model

    model = load_source_model()
    for words in SENTENCES:
        enc = encoder.tokenizer.encode(words, is_pretokenized=True)  # with [CLS]/[SEP]
        ids = np.array([enc.ids], np.int64)
        feeds = {
            "input_ids": ids,
            "attention_mask": np.ones_like(ids),
            "token_type_ids": np.zeros_like(ids),
        }
        got = encoder.session.run(["last_hidden_state"], feeds)[0][0]  # [L, 384]
        with torch.no_grad():
            out = model(**{k: torch.from_numpy(v) for k, v in feeds.items()})
        expected = out.last_hidden_state[0].numpy()
        assert cosine(got, expected).min() > 0.999

        word_ids = np.array([-1 if w is None else w for w in enc.word_ids])
        expected_words = np.stack([expected[word_ids == i].mean(0) for i in range(len(words))])
        assert cosine(encoder.encode_utterance(words), expected_words).min() > 0.999


def test_word_count_dtype_and_context(encoder):
    river = "we sat on the bank of the river".split()
    money = "she took the cash to the bank".split()
    a, b = encoder.encode_utterance(river), encoder.encode_utterance(money)
    assert a.shape == (len(river), 384) and b.shape == (len(money), 384)
    assert a.dtype == np.float32
    # the same word in two contexts gets different vectors; the same context, the same vector
    assert cosine(a[river.index("bank")], b[money.index("bank")]) < 0.95
    np.testing.assert_array_equal(encoder.encode_utterance(river), a)


def test_empty_and_tokenless_words(encoder):
    assert encoder.encode_utterance([]).shape == (0, 384)
    out = encoder.encode_utterance(["hello", "", "world"])
    assert out.shape == (3, 384)
    assert not out[1].any() and out[0].any() and out[2].any()
    assert encoder.encode_utterance([""]).shape == (1, 384)


def test_batched_matches_single(encoder):
    batched = encoder.encode_utterances(SENTENCES + [[]])
    assert [v.shape[0] for v in batched] == [len(s) for s in SENTENCES] + [0]
    for words, vectors in zip(SENTENCES, batched):
        np.testing.assert_allclose(vectors, encoder.encode_utterance(words), atol=1e-4)


def test_long_utterance_is_chunked(encoder):
    words = ("the quick brown fox jumps over the lazy dog " * 80).split()  # 720 words, > 256 tokens
    vectors = encoder.encode_utterance(words)
    assert vectors.shape == (len(words), 384)
    assert np.isfinite(vectors).all() and np.abs(vectors).sum(axis=1).min() > 0
    assert len(encoder._chunks(0, words)) == 3  # 720 tokens in chunks of at most 254


def test_word_longer_than_a_chunk(encoder):
    vectors = encoder.encode_utterance(["!" * 300, "hi"])  # 300 tokens for one word: truncated
    assert vectors.shape == (2, 384) and np.isfinite(vectors).all() and vectors[1].any()


def test_serving_side_needs_no_torch():
    import subprocess
    import sys

    code = (
        "import sys; sys.modules['torch'] = None\n"
        "from bodyformer.speech.text_encoder import TextEncoder\n"
        f"print(TextEncoder.load({str(ENCODER_DIR)!r}).encode_utterance(['hi']).shape)\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert result.stdout.strip() == "(1, 384)"
