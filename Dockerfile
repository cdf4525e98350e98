# syntax=docker/dockerfile:1
# BodyFormer gesture service: REST on 8000, gRPC on 50051, one process (`bodyformer serve`).
#
#   docker build -t bodyformer:0.1.0 .
#   docker run --rm -p 8000:8000 -p 50051:50051 bodyformer:0.1.0
#   # another model store instead of the baked-in one (it must hold text-encoders/ too):
#   docker run --rm -p 8000:8000 -v /srv/my-store:/models:ro bodyformer:0.1.0
#   # or anywhere else:  -v /srv/my-store:/mnt/store:ro -e BODYFORMER_MODEL_STORE=/mnt/store
#
#   # no registry or index reachable: a base made from Debian's packages, wheels made on the host
#   # (docs/deployment.md; tests/deploy/test_image.py builds and runs the image this way):
#   docker build --build-arg PYTHON_IMAGE=localhost/bodyformer-base:bookworm \
#     --build-context wheelhouse=build/wheelhouse -t bodyformer:0.1.0 .
#
# Needs BuildKit (the default builder since Docker 23) or podman for the bind mounts. Under podman,
# `podman build --format docker` keeps the HEALTHCHECK (OCI images have none).

# Pinned base; pin the digest as well (python:3.11.11-slim-bookworm@sha256:...) where the
# build can reach the registry to look it up.
ARG PYTHON_IMAGE=python:3.11.11-slim-bookworm

# --- wheelhouse: empty. An offline build replaces this stage with a folder of wheels
# (`--build-context wheelhouse=DIR`; deploy/image/wheelhouse.sh makes one): then the build stage
# installs from those alone (--no-index), its isolated build environment included.
FROM scratch AS wheelhouse

# --- build: the project's wheel, with its gRPC stubs, and every wheel the runtime needs ---------
FROM ${PYTHON_IMAGE} AS build
WORKDIR /src
COPY pyproject.toml setup.py README.md ./
COPY proto/ proto/
COPY bodyformer/ bodyformer/
COPY service/ service/
# Building the wheel generates the stubs into it (setup.py) with the grpcio-tools pinned in
# pyproject.toml's [build-system]; pip installs that in an isolated build environment, so it
# never reaches /wheels. (torch is not needed either: the default model's ONNX graphs are
# committed in model_store/, exported beforehand.)
RUN --mount=type=bind,from=wheelhouse,target=/wheelhouse \
    if [ -n "$(ls -A /wheelhouse)" ]; then set -- --no-index --find-links /wheelhouse; fi \
 && pip wheel --no-cache-dir "$@" --wheel-dir /wheels .

# --- runtime: no torch, no compilers, no build tools -----------------------------------------
FROM ${PYTHON_IMAGE} AS runtime
ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    # numba (via librosa) caches compiled functions beside their source, which is read-only
    # here; /tmp is writable (an emptyDir in Kubernetes, where the root file system is read-only)
    NUMBA_CACHE_DIR=/tmp/numba-cache \
    BODYFORMER_HOST=0.0.0.0 \
    BODYFORMER_PORT=8000 \
    BODYFORMER_GRPC_PORT=50051 \
    BODYFORMER_MODEL_STORE=/models

# A fixed numeric uid, so Kubernetes' runAsNonRoot can check it.
RUN groupadd --system --gid 10001 bodyformer \
 && useradd --system --uid 10001 --gid 10001 --create-home --home-dir /home/bodyformer \
      --shell /usr/sbin/nologin bodyformer

# Installed from the build stage's wheels only (--no-index): the image holds exactly the
# versions built there. The bind mount keeps the wheels themselves out of every layer. The
# build fails if torch or grpcio-tools got in through a dependency.
RUN --mount=type=bind,from=build,source=/wheels,target=/wheels \
    pip install --no-cache-dir --no-index --find-links /wheels /wheels/bodyformer-*.whl \
 && python -c "import importlib.util as u, sys; sys.exit(u.find_spec('torch') is not None or u.find_spec('grpc_tools') is not None)"

# The default model store, read-only for the service user. No VOLUME instruction on purpose:
# it would copy the store into a new anonymous volume on every `docker run`, and Kubernetes
# ignores it anyway; mount a store over /models (or set BODYFORMER_MODEL_STORE) instead.
COPY model_store/ /models/

USER 10001:10001
WORKDIR /home/bodyformer
EXPOSE 8000 50051

# Ready, not just live: the default model is loaded. urllib raises on a 503, so the exit code
# says which. Kubernetes ignores HEALTHCHECK and uses the chart's probes.
HEALTHCHECK --interval=15s --timeout=5s --start-period=60s --retries=3 \
  CMD ["python", "-c", "import os, urllib.request; urllib.request.urlopen('http://127.0.0.1:%s/v2/health/ready' % os.environ.get('BODYFORMER_PORT', '8000'), timeout=4)"]

# SIGTERM (the default stop signal): readiness goes false, requests in flight finish within
# BODYFORMER_SHUTDOWN_GRACE_SECONDS, then the process exits. Give `docker stop` a longer -t.
ENTRYPOINT ["bodyformer"]
CMD ["serve"]
