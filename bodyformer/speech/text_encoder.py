"""Contextual word vectors from the exported MiniLM encoder (onnxruntime + tokenizers, no torch).

Each word's vector is the mean of its sub-word token states, computed with the whole utterance
as context (paper sec. 3.1: BERT per word). The encoder directory is written by
`python -m bodyformer.export.text_encoder` and holds model.onnx, tokenizer.json, encoder.json.
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
import onnxruntime as ort
from tokenizers import Tokenizer

_BATCH_SIZE = 16  # chunks per onnxruntime call in encode_utterances


class WordTokenizer(Protocol):
    """What TextEncoder needs of a tokenizer: tokenizers' Tokenizer before 1.0, CompiledTokenizer from 1.0 on."""

    def encode_batch(self, inputs: list[str], *, add_special_tokens: bool = ...) -> list: ...

    def token_to_id(self, token: str) -> int | None: ...


def _without_truncation_or_padding(tokenizer: Tokenizer) -> WordTokenizer:
    """What encodes, with neither truncation nor padding (the shipped tokenizer.json truncates and pads
    to 128; chunking and batching are ours): the tokenizer itself before tokenizers 1.0, its compiled
    form from 1.0 on."""
    if hasattr(tokenizer, "compile"):  # tokenizers >= 1.0
        tokenizer.truncation = None
        tokenizer.padding = None
        return tokenizer.compile()
    tokenizer.no_truncation()
    tokenizer.no_padding()
    return tokenizer


@dataclass(frozen=True)
class _Chunk:
    """A run of whole words that fits in one encoder call, with [CLS]/[SEP] around it."""

    utterance: int  # index of the utterance it came from
    ids: np.ndarray  # [L] int64 token ids, specials included
    word_index: np.ndarray  # [L - 2] the word (index in the utterance) of each inner token


class TextEncoder:
    """MiniLM token states averaged per word: `encode_utterance(words) -> [W, hidden_size]`.

    Words that tokenise to nothing (empty strings, characters the vocabulary drops) get zero
    vectors. An utterance longer than `max_tokens` (256, with [CLS]/[SEP]) is split into chunks
    of whole words, each encoded with its own context.
    """

    def __init__(self, session: ort.InferenceSession, tokenizer: WordTokenizer, manifest: dict) -> None:
        self.session = session
        self.tokenizer = tokenizer
        self.manifest = manifest
        self.hidden_size = int(manifest["hidden_size"])
        self.max_tokens = int(manifest["max_tokens"])
        self._cls = self._special_id("[CLS]")
        self._sep = self._special_id("[SEP]")
        self._pad = self._special_id("[PAD]")

    @classmethod
    def load(cls, directory: str | Path, threads: int = 1) -> TextEncoder:
        """Open the encoder directory: an onnxruntime CPU session and the tokenizer."""
        directory = Path(directory)
        manifest_path = directory / "encoder.json"
        if not manifest_path.is_file():
            raise FileNotFoundError(f"no text encoder manifest at {manifest_path}")
        manifest = json.loads(manifest_path.read_text())
        files = manifest["files"]
        model_path, tokenizer_path = directory / files["model"], directory / files["tokenizer"]
        for path in (model_path, tokenizer_path):
            if not path.is_file():
                raise FileNotFoundError(f"text encoder file missing: {path}")

        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        session = ort.InferenceSession(
            str(model_path), sess_options=options, providers=["CPUExecutionProvider"]
        )
        return cls(session, _without_truncation_or_padding(Tokenizer.from_file(str(tokenizer_path))), manifest)

    def _special_id(self, token: str) -> int:
        token_id = self.tokenizer.token_to_id(token)
        if token_id is None:
            raise ValueError(f"tokenizer has no {token} token")
        return token_id

    def encode_utterance(self, words: list[str]) -> np.ndarray:
        """Contextual vectors of one utterance's words: float32 [W, hidden_size]."""
        return self.encode_utterances([words])[0]

    def encode_utterances(self, utterances: list[list[str]]) -> list[np.ndarray]:
        """`encode_utterance` for many utterances, chunks batched: list of [W_i, hidden_size]."""
        sums = [np.zeros((len(words), self.hidden_size), np.float64) for words in utterances]
        counts = [np.zeros(len(words), np.int64) for words in utterances]
        chunks = [c for i, words in enumerate(utterances) for c in self._chunks(i, words)]
        chunks.sort(key=lambda c: len(c.ids))  # similar lengths together: less padding
        for start in range(0, len(chunks), _BATCH_SIZE):
            batch = chunks[start : start + _BATCH_SIZE]
            states = self._run(batch)  # [B, L, hidden]
            for chunk, chunk_states in zip(batch, states):
                inner = chunk_states[1 : len(chunk.ids) - 1]  # drop [CLS], [SEP] and padding
                # a chunk holds a contiguous run of words; sum their tokens with a one-hot matmul
                first = chunk.word_index[0]
                local = chunk.word_index - first  # [T]
                onehot = local[None, :] == np.arange(local[-1] + 1)[:, None]  # [n_words, T]
                rows = slice(first, first + len(onehot))
                sums[chunk.utterance][rows] += onehot.astype(np.float32) @ inner
                counts[chunk.utterance][rows] += onehot.sum(axis=1)
        # words without tokens keep count 0 and a zero vector
        return [
            (s / np.maximum(c, 1)[:, None]).astype(np.float32) for s, c in zip(sums, counts)
        ]

    def _chunks(self, utterance: int, words: list[str]) -> list[_Chunk]:
        """Tokenise the words as given and cut the tokens into chunks at word boundaries."""
        # each word on its own, as a pre-tokenised input is tokenised: a word's tokens never depend
        # on its neighbours (tokenizers 1.0 dropped is_pretokenized and word_ids)
        per_word = [encoding.ids for encoding in self.tokenizer.encode_batch(words, add_special_tokens=False)]
        ids = np.fromiter(itertools.chain.from_iterable(per_word), np.int64)
        word_ids = np.repeat(np.arange(len(words)), [len(tokens) for tokens in per_word])
        if len(ids) == 0:
            return []
        budget = self.max_tokens - 2  # room for [CLS] and [SEP]
        # a word's tokens are contiguous: word k spans [starts[k], ends[k])
        starts = np.flatnonzero(np.r_[True, word_ids[1:] != word_ids[:-1]])
        ends = np.r_[starts[1:], len(ids)]
        bounds: list[tuple[int, int]] = []
        begin = 0
        for word_start, word_end in zip(starts, ends):
            # start a new chunk before a word that would overflow a non-empty one
            if word_end - begin > budget and word_start > begin:
                bounds.append((begin, word_start))
                begin = word_start
        bounds.append((begin, len(ids)))
        chunks = []
        for lo, hi in bounds:
            hi = min(hi, lo + budget)  # a single word longer than the budget keeps its first tokens
            chunk_ids = np.concatenate([[self._cls], ids[lo:hi], [self._sep]]).astype(np.int64)
            chunks.append(_Chunk(utterance, chunk_ids, word_ids[lo:hi]))
        return chunks

    def _run(self, batch: list[_Chunk]) -> np.ndarray:
        """Encoder states of a padded batch of chunks: [B, L, hidden_size]."""
        length = max(len(c.ids) for c in batch)
        input_ids = np.full((len(batch), length), self._pad, np.int64)
        attention_mask = np.zeros((len(batch), length), np.int64)
        for row, chunk in enumerate(batch):
            input_ids[row, : len(chunk.ids)] = chunk.ids
            attention_mask[row, : len(chunk.ids)] = 1
        feeds = {
            "input_ids": input_ids,
            "attention_mask": attention_mask,
            "token_type_ids": np.zeros_like(input_ids),  # one segment
        }
        return self.session.run(["last_hidden_state"], feeds)[0]
