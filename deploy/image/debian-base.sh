#!/usr/bin/env bash
# A Python 3.11 base for the Dockerfile made from Debian bookworm's packages with mmdebstrap (run as
# root), for a machine that reaches a Debian mirror but no container registry:
#   deploy/image/debian-base.sh base.tar
#   podman import base.tar localhost/bodyformer-base:bookworm      (or docker import)
#   make image PYTHON_IMAGE=localhost/bodyformer-base:bookworm WHEELHOUSE=DIR
# python and pip are a virtual environment's at /usr/local, on the default PATH as in the official
# image. Bookworm, since its Python is the image's 3.11 (the wheels are built for it).
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 OUT.tar" >&2; exit 2; }
# essential, not apt: the image installs nothing with apt; passwd for the Dockerfile's useradd,
# libstdc++6 for the C++ in the wheels (grpcio-tools, onnxruntime, llvmlite);
# merged /usr as Debian has it (without the hook the usrmerge package pulls in perl). No docs,
# manual pages or translations, as in the official slim image.
mmdebstrap --quiet --variant=essential --include=python3,python3-venv,ca-certificates,passwd,libstdc++6 \
  --hook-dir=/usr/share/mmdebstrap/hooks/merged-usr \
  --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-include=/usr/share/doc/*/copyright' \
  --dpkgopt='path-exclude=/usr/share/man/*' --dpkgopt='path-exclude=/usr/share/info/*' \
  --dpkgopt='path-exclude=/usr/share/locale/*' \
  --customize-hook='chroot "$1" python3 -m venv /usr/local' \
  bookworm "$1"
