"""The Dockerfile: hadolint-clean, and the properties the deployment relies on, read from its text.
test_image.py builds the image and runs it."""
from __future__ import annotations

import re
import subprocess

from deploykit import ROOT, tool

DOCKERFILE = ROOT / "Dockerfile"


def stages() -> list[list[str]]:
    """The Dockerfile's instructions (continuation lines joined), split by FROM."""
    text = re.sub(r"\\\n", " ", DOCKERFILE.read_text())
    lines = [line.strip() for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")]
    result: list[list[str]] = []
    for line in lines:
        if line.upper().startswith("FROM "):
            result.append([])
        if result:
            result[-1].append(line)
    return result


def test_hadolint_passes():
    result = subprocess.run([tool("hadolint"), "--failure-threshold", "info", str(DOCKERFILE)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stdout + result.stderr


def test_multi_stage_with_a_pinned_slim_python():
    text = DOCKERFILE.read_text()
    base = re.search(r"^ARG PYTHON_IMAGE=(\S+)$", text, re.M).group(1)
    # a full patch version, not a moving tag like 3.11-slim or latest
    assert re.fullmatch(r"python:3\.11\.\d+-slim(-\w+)?(@sha256:[0-9a-f]{64})?", base), base
    froms = [stage[0] for stage in stages()]
    # the empty wheelhouse stage, which --build-context wheelhouse=DIR replaces
    assert froms == ["FROM scratch AS wheelhouse", "FROM ${PYTHON_IMAGE} AS build", "FROM ${PYTHON_IMAGE} AS runtime"]
    assert stages()[0] == ["FROM scratch AS wheelhouse"]


def test_build_stage_builds_the_wheel_whose_build_generates_the_stubs():
    build = " ".join(stages()[1])
    assert "setup.py" in build  # its build_py generates the stubs
    assert "pip wheel" in build
    # grpcio-tools comes from [build-system] into pip's isolated build environment, never /wheels
    assert "grpcio-tools" not in build and "--no-build-isolation" not in build
    # offline when given wheels: the isolated build environment then installs from them too
    assert "from=wheelhouse" in build and "--no-index --find-links /wheelhouse" in build


def test_runtime_stage():
    runtime = stages()[-1]
    joined = "\n".join(runtime)
    assert "torch" not in re.sub(r"find_spec\('torch'\)", "", joined), "the runtime stage must not install torch"
    assert "find_spec('torch')" in joined  # the build fails if torch got in through a dependency
    assert "find_spec('grpc_tools')" in joined  # or grpcio-tools, a build requirement only
    user = [line.split()[1] for line in runtime if line.startswith("USER ")]
    assert user and not user[-1].startswith(("0", "root")), user
    exposed = {port for line in runtime if line.startswith("EXPOSE ") for port in line.split()[1:]}
    assert exposed == {"8000", "50051"}
    health = [line for line in runtime if line.startswith("HEALTHCHECK ")]
    assert health and "/v2/health/ready" in health[0] and "urllib" in health[0] and "curl" not in health[0]
    assert any(re.match(r"COPY (--\S+ )*model_store/? /models/?$", line) for line in runtime)
    assert "BODYFORMER_MODEL_STORE=/models" in joined  # the store path, which a volume may replace
    assert runtime[-2:] == ['ENTRYPOINT ["bodyformer"]', 'CMD ["serve"]']


def test_the_context_holds_what_the_dockerfile_copies():
    """.dockerignore ignores everything but the listed paths: every COPY source must be listed
    and exist, and nothing built or cached locally may leak in."""
    allowed = {line[1:].rstrip("/") for line in (ROOT / ".dockerignore").read_text().splitlines()
               if line.startswith("!")}
    sources = [part.rstrip("/") for stage in stages() for line in stage
               if line.startswith("COPY ") and "--from" not in line for part in line.split()[1:-1]]
    assert sources, "no COPY found"
    for source in sources:
        assert source in allowed, f"{source} is copied but .dockerignore leaves it out"
        assert (ROOT / source).exists(), source
    ignore = (ROOT / ".dockerignore").read_text()
    assert "service/_generated/" in ignore  # regenerated in the build stage, never stale
