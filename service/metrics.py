"""Prometheus metrics, in a registry of their own per app (tests build several apps in one process)."""
from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, generate_latest
from prometheus_client.core import CounterMetricFamily
from prometheus_client.registry import Collector

from service.errors import as_service_error
from service.logs import RequestContext

_LABELS = ("model", "version", "transport")
# Seconds: from a few ms (short clips on a warm model) to minutes (long audio, many samples).
_BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 120, 300)


class Metrics:
    def __init__(self) -> None:
        self.registry = CollectorRegistry()
        r = self.registry
        self.requests = Counter("bodyformer_requests", "Generation requests", _LABELS, registry=r)
        self.failures = Counter("bodyformer_request_failures", "Generation requests that failed",
                                (*_LABELS, "error"), registry=r)
        self.queue_seconds = Histogram("bodyformer_queue_seconds", "Wait for an inference thread",
                                       _LABELS, buckets=_BUCKETS, registry=r)
        self.compute_seconds = Histogram("bodyformer_compute_seconds",
                                         "Decode, features and sampling on the inference thread",
                                         _LABELS, buckets=_BUCKETS, registry=r)
        self.samples = Counter("bodyformer_samples_generated", "Gesture sequences generated", _LABELS, registry=r)
        self.frames = Counter("bodyformer_frames_generated", "Motion frames generated (all samples)",
                              _LABELS, registry=r)
        self.in_flight = Gauge("bodyformer_generations_in_flight", "Generations admitted and not finished",
                               registry=r)
        self.models_loaded = Gauge("bodyformer_models_loaded", "Model versions loaded and ready",
                                   ("model",), registry=r)

    def watch_live_streams(self, open_streams: Callable[[], int], limit: int) -> None:
        """Export the open live streams, read at each scrape, and their limit: open / limit is how full a
        replica is, the signal to scale live serving on (CPU lags it: a stream costs little until it talks)."""
        Gauge("bodyformer_live_streams_open", "Live streams open now", registry=self.registry).set_function(open_streams)
        Gauge("bodyformer_live_streams_limit", "Live streams a replica admits (max_live_streams)",
              registry=self.registry).set(limit)

    def watch_engines(self, counts: Callable[[], Iterable[tuple[str, str, int, int, float]]]) -> None:
        """Export the step engines' counters, read at each scrape from `counts()`: (model, version, steps,
        rows served, seconds in steps) per loaded version with an engine. rate(rows) / rate(steps) is the
        mean batch; rate(busy seconds) near 1, one thread running batches all the time: add replicas."""
        self.registry.register(_EngineCollector(counts))

    @staticmethod
    def labels(ctx: RequestContext) -> tuple[str, str, str]:
        return ctx.model or "", str(ctx.version or ""), ctx.transport

    @contextmanager
    def count_request(self, ctx: RequestContext) -> Iterator[None]:
        """Count one generation request: its failure by error code, or its samples and frames."""
        try:
            yield
        except Exception as error:
            self.failures.labels(*self.labels(ctx), as_service_error(error).code).inc()
            raise
        else:
            if ctx.frames is not None:
                self.samples.labels(*self.labels(ctx)).inc(ctx.samples or 0)
                self.frames.labels(*self.labels(ctx)).inc((ctx.samples or 0) * ctx.frames)
        finally:
            self.requests.labels(*self.labels(ctx)).inc()

    def render(self) -> bytes:
        return generate_latest(self.registry)


class _EngineCollector(Collector):
    def __init__(self, counts: Callable[[], Iterable[tuple[str, str, int, int, float]]]) -> None:
        self._counts = counts

    def collect(self) -> Iterator[CounterMetricFamily]:
        steps = CounterMetricFamily("bodyformer_engine_steps", "Batched decoder steps run by the step engine",
                                    labels=("model", "version"))
        rows = CounterMetricFamily("bodyformer_engine_rows", "Sample rows those steps decoded (rows / steps: "
                                   "the mean batch)", labels=("model", "version"))
        busy = CounterMetricFamily("bodyformer_engine_busy_seconds", "Seconds the thread running the step "
                                   "engine's batches spent in steps (rate near 1: saturated)", labels=("model", "version"))
        for model, version, step_count, row_count, seconds in self._counts():
            steps.add_metric((model, version), step_count)
            rows.add_metric((model, version), row_count)
            busy.add_metric((model, version), seconds)
        yield steps
        yield rows
        yield busy
