"""Export a BodyFormer's encoder and decoder step to ONNX files, and describe their IO as data."""
from __future__ import annotations

import warnings
from pathlib import Path

import onnx
import torch

from bodyformer.export.graphs import BatchDecoderStepGraph, DecoderStepGraph, EncoderGraph
from bodyformer.nn.model import BodyFormer
from bodyformer.runtime.manifest import GraphSpec, TensorSpec
from bodyformer.runtime.sessions import cache_names

ENCODER_FILE = "encoder.onnx"
DECODER_STEP_FILE = "decoder_step.onnx"
DECODER_BATCH_FILE = "decoder_batch.onnx"
_ONNX_DTYPES = {onnx.TensorProto.FLOAT: "float32", onnx.TensorProto.INT64: "int64"}


def graph_spec(path: Path) -> GraphSpec:
    """The named, typed, shaped inputs and outputs of an ONNX file, as the manifest lists them."""
    graph = onnx.load(str(path), load_external_data=False).graph

    def specs(values) -> tuple[TensorSpec, ...]:
        return tuple(TensorSpec(v.name, _ONNX_DTYPES[v.type.tensor_type.elem_type],
                                tuple(d.dim_param or d.dim_value for d in v.type.tensor_type.shape.dim))
                     for v in values)

    return GraphSpec(file=path.name, inputs=specs(graph.input), outputs=specs(graph.output))


def _export(module: torch.nn.Module, args: tuple, path: Path, input_names: list[str], output_names: list[str],
            dynamic_shapes: tuple) -> GraphSpec:
    with warnings.catch_warnings(), torch.no_grad():
        warnings.simplefilter("ignore")  # the exporter's notes on renamed axes are not actionable
        program = torch.onnx.export(module.eval(), args, input_names=input_names, output_names=output_names,
                                    dynamic_shapes=dynamic_shapes, dynamo=True, optimize=True, verbose=False)
    program.save(str(path))
    return graph_spec(path)


def export_graphs(model: BodyFormer, directory: Path) -> dict[str, GraphSpec]:
    """Write encoder.onnx, decoder_step.onnx, decoder_batch.onnx and posterior.onnx (style references)
    into `directory`; returns their specs by name."""
    c = model.config
    L, H, dh, W, P = c.n_decoder_layers, c.n_heads, c.d_model // c.n_heads, c.window, c.pose_dim
    batch, frames, samples = torch.export.Dim("batch"), torch.export.Dim("frames", max=W), torch.export.Dim("samples")
    cache = torch.export.Dim("cache", max=W)  # the self-attention cache grows with the window (runtime.sessions)
    cross, cached, new = cache_names(L)
    # example sizes differ from each other and from every fixed size, so no axis is specialised
    B, T, N, C = 2, min(W, 7), 3, min(W, 5)
    per_frame = {0: batch, 1: frames}
    encoder = _export(
        EncoderGraph(model),
        (torch.zeros(B, T, c.speech_dim), torch.zeros(B, T, dtype=torch.int64), torch.zeros(B, T)),
        directory / ENCODER_FILE, ["speech", "mode", "mode_time"], cross, (per_frame, per_frame, per_frame))
    # cross keys/values have batch 1: the N samples of a request share one utterance, attention broadcasts
    # distinct tensors per layer: torch.export would treat one object passed twice as one input
    cross_args = [torch.zeros(1, H, dh, T) if i % 2 == 0 else torch.zeros(1, H, T, dh) for i in range(2 * L)]
    cached_args = [torch.zeros(N, H, dh, C) if i % 2 == 0 else torch.zeros(N, H, C, dh) for i in range(2 * L)]
    decoder = _export(
        DecoderStepGraph(model),
        (torch.zeros(N, P), torch.tensor([1]), torch.zeros(N, dtype=torch.int64), torch.zeros(N),
         torch.zeros(N, c.d_model), *cross_args, *cached_args),
        directory / DECODER_STEP_FILE, ["prev_pose", "step", "mode", "mode_time", "eta", *cross, *cached],
        ["pose", *new],
        ({0: samples}, None, {0: samples}, {0: samples}, {0: samples},
         (*[{3: frames}, {2: frames}] * L, *[{0: samples, 3: cache}, {0: samples, 2: cache}] * L)))  # varargs, one tuple
    from bodyformer.export.posterior_graph import export_posterior  # imports this module's _export

    return {"encoder": encoder, "decoder_step": decoder, "decoder_batch": export_batch_graph(model, directory),
            "posterior": export_posterior(model, directory)}


def export_batch_graph(model: BodyFormer, directory: Path) -> GraphSpec:
    """Write decoder_batch.onnx (graphs.BatchDecoderStepGraph) into `directory`; also for a version
    directory exported before it existed, from the same checkpoint (docs/lab/engine-measurements.md)."""
    c = model.config
    L, H, dh, W, P = c.n_decoder_layers, c.n_heads, c.d_model // c.n_heads, c.window, c.pose_dim
    rows, frames, cache = torch.export.Dim("rows"), torch.export.Dim("frames", max=W), torch.export.Dim("cache", max=W)
    cross, cached, new = cache_names(L)
    R, T, C = 3, min(W, 7), min(W, 5)  # distinct, so no axis is specialised
    cross_args = [torch.zeros(R, H, dh, T) if i % 2 == 0 else torch.zeros(R, H, T, dh) for i in range(2 * L)]
    cached_args = [torch.zeros(R, H, dh, C) if i % 2 == 0 else torch.zeros(R, H, C, dh) for i in range(2 * L)]
    per_row = {0: rows}
    return _export(
        BatchDecoderStepGraph(model),
        (torch.zeros(R, P), torch.tensor([1, 2, 0]), torch.zeros(R, dtype=torch.int64), torch.zeros(R),
         torch.zeros(R, c.d_model), torch.tensor([T, T - 1, T]), *cross_args, *cached_args),
        directory / DECODER_BATCH_FILE,
        ["prev_pose", "step", "mode", "mode_time", "eta", "memory_frames", *cross, *cached], ["pose", *new],
        (per_row, per_row, per_row, per_row, per_row, per_row,
         (*[{0: rows, 3: frames}, {0: rows, 2: frames}] * L, *[{0: rows, 3: cache}, {0: rows, 2: cache}] * L)))
