"""Directing a generation beyond its speech (issue 41): where it starts, which style it takes, where it ends.

- Continuation: every sample of an answer carries a token (`Continuation.encode`, base64url, under
  4 KB for the demo models) holding what the next request needs to go on from it: the sample's last
  frames (as many as a decoding window's take-over forces, `continuation_frames`), quantised to a
  byte per number against each channel's own range, and its latent. A request that continues from
  it decodes as if those frames were the end of a previous window (runtime.decoding's prefix):
  teacher-forced, never sent again, their speech the features of silence, and the take-over's jump
  faded out. The token is stateless: nothing is kept on the server between the two requests.
- Style: `style` names a part of the prior (the components of the training recordings of that style,
  the manifest's `styles`); `style_strength` moves each draw from the whole prior's component
  towards the style's (runtime.prior.Prior.sample). A style reference, a motion clip on the model's
  skeleton, is encoded by the posterior (posterior.onnx) with the modes of continuous speech, and
  the style half of its mean replaces every sample's.
- End pose: `end_pose="start"` brings the last second back to the model's start pose, the pose it
  decodes first from silence and the prior's mean, so clips can be cut and looped there.
"""
from __future__ import annotations

import base64
import binascii
import struct
import zlib
from dataclasses import dataclass

import numpy as np

TOKEN_FORMAT = 1  # the first byte of every token; bumped when the layout changes
END_POSES = ("start",)
REFERENCE_STYLE = "reference"  # the style a sample styled by a reference clip reports
_HEAD = struct.Struct("<BIHHH")  # format, version, frames K, pose width P, latent size d


class DirectionError(ValueError):
    """A direction the model cannot follow; `field` names the request field at fault."""

    def __init__(self, message: str, field: str) -> None:
        super().__init__(message)
        self.field = field


class ContinuationError(DirectionError):
    """A continuation token that does not decode, or is another model's."""

    def __init__(self, message: str) -> None:
        super().__init__(f"continue_from: {message}", "continue_from")


@dataclass(frozen=True)
class Continuation:
    """What a sample hands on to the request that continues it."""

    model: str  # the model's name in its manifest
    version: int
    poses: np.ndarray  # [K, P] float32: the sample's last K poses, normalised (the decoder's own space)
    latent: np.ndarray  # [d] float32: the sample's eta
    style: str = ""  # the style the sample drew ("" for a model without named styles)

    def encode(self) -> str:
        """The token: base64url without padding of the format byte, then zlib of the fields."""
        K, P = self.poses.shape
        low, high = self.poses.min(0), self.poses.max(0)
        scale = np.where(high > low, high - low, 1.0)
        codes = np.round((self.poses - low) / scale * 255).astype(np.uint8)  # [K,P]
        name, style = self.model.encode(), self.style.encode()
        body = b"".join([
            _HEAD.pack(TOKEN_FORMAT, self.version, K, P, len(self.latent)),
            bytes([len(name)]), name, bytes([len(style)]), style,
            low.astype(np.float16).tobytes(), scale.astype(np.float16).tobytes(), codes.tobytes(),
            self.latent.astype(np.float16).tobytes()])
        return base64.urlsafe_b64encode(bytes([TOKEN_FORMAT]) + zlib.compress(body, 9)).rstrip(b"=").decode()

    @classmethod
    def decode(cls, token: str) -> "Continuation":
        """The token's contents; ContinuationError when it is not one this format writes."""
        try:
            raw = base64.urlsafe_b64decode(token.strip() + "=" * (-len(token.strip()) % 4))
            if not raw or raw[0] != TOKEN_FORMAT:
                raise ContinuationError("not a continuation token of this server's format "
                                        f"(format {raw[0] if raw else 'none'}, expected {TOKEN_FORMAT})")
            body = zlib.decompress(raw[1:])
            _, version, K, P, d = _HEAD.unpack_from(body)
            at = _HEAD.size
            name_length = body[at]
            name = body[at + 1:at + 1 + name_length].decode()
            at += 1 + name_length
            style_length = body[at]
            style = body[at + 1:at + 1 + style_length].decode()
            at += 1 + style_length
            arrays = []
            for dtype, count in ((np.float16, P), (np.float16, P), (np.uint8, K * P), (np.float16, d)):
                size = np.dtype(dtype).itemsize * count
                if at + size > len(body):
                    raise ContinuationError("the token is cut short")
                arrays.append(np.frombuffer(body, dtype, count, at).astype(np.float32))
                at += size
        except (binascii.Error, ValueError, zlib.error, struct.error, IndexError, UnicodeDecodeError) as error:
            if isinstance(error, ContinuationError):
                raise
            raise ContinuationError(f"not a continuation token: {error}") from None
        if at != len(body) or K == 0:
            raise ContinuationError("not a continuation token: its fields do not add up")
        low, scale, codes, latent = arrays
        poses = low + codes.reshape(K, P) / 255 * scale
        return cls(name, version, poses.astype(np.float32), latent, style)


@dataclass(frozen=True)
class Direction:
    """How a generation is directed besides its speech; the default directs nothing."""

    continuation: Continuation | None = None  # start from a previous sample's last frames, keeping its style
    style: str | None = None  # a name of the manifest's styles
    style_strength: float = 1.0  # 0: the whole prior, 1: the style's part only
    end_pose: str | None = None  # "start": back at the model's start pose on the last frame
    style_latent: np.ndarray | None = None  # [style_dims]: a reference clip's style half (GestureModel.style_latent)


@dataclass(frozen=True)
class Latents:
    """A generation's latents and the style each drew."""

    eta: np.ndarray  # [N,d]
    styles: tuple[str, ...]  # per sample its style's name, "" where the model names none


def end_weights(frames: int, total: int) -> np.ndarray:
    """[total] per frame, how far end_pose=start pulls it to the start pose: 0 until the last `frames`,
    then a smoothstep to 1 on the last frame."""
    weights = np.zeros(total, np.float32)
    n = min(frames, total)
    x = np.arange(1, n + 1, dtype=np.float32) / n
    weights[total - n:] = x * x * (3 - 2 * x)
    return weights
