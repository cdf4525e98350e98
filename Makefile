# The two set-up commands of the README are `make serve` and `make test`; both build .venv/ first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
# pytest's arguments, e.g. `make test PYTEST_ARGS="tests/motion -x"`
PYTEST_ARGS ?=

.PHONY: serve test venv venv-train venv-blender web-deps system-deps deploy-tools render image wheelhouse screenshot load-test clean

# Serving dependencies only: the service never needs torch. Installing generates the gRPC stubs
# (setup.py), so a changed proto reinstalls.
$(BIN)/bodyformer: pyproject.toml setup.py proto/bodyformer/v1/gesture.proto
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --upgrade --quiet pip
	$(BIN)/pip install --quiet -e .
	touch $@

venv: $(BIN)/bodyformer

# Training, export, evaluation and tests: torch and the test tools on top.
$(VENV)/.train-installed: $(BIN)/bodyformer
	$(BIN)/pip install --quiet -e '.[train,test]'
	touch $@

venv-train: $(VENV)/.train-installed

# Blender as a Python module (bpy from PyPI) for the GLB import test: its own venv, since bpy
# pins numpy < 2 and the project's venv has numpy 2.
BLENDER_VENV := .venv-blender
$(BLENDER_VENV)/.installed:
	$(PYTHON) -m venv $(BLENDER_VENV)
	$(BLENDER_VENV)/bin/pip install --quiet bpy==5.0.1
	touch $@

venv-blender: $(BLENDER_VENV)/.installed

# The page's npm packages: three-vrm for the avatar tests, the Khronos glTF validator.
web/node_modules/.package-lock.json: web/package-lock.json
	cd web && npm ci --no-audit --no-fund

web-deps: web/node_modules/.package-lock.json

# espeak-ng makes the demo corpus and the speech fixtures, with Flite's CMU voices and Festival's HTS
# voice (bodyformer/data/tts.py); Debian's Chromium runs the page tests.
system-deps:
	@command -v espeak-ng >/dev/null && [ -e /usr/include/espeak-ng/speak_lib.h ] && command -v flite >/dev/null && \
	  command -v festival >/dev/null && [ -d /usr/share/festival/voices/us/cmu_us_slt_arctic_hts ] || \
	  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq espeak-ng libespeak-ng-dev flite festival \
	    festvox-us-slt-hts >/dev/null; }
	tests/web/install-browser.sh

serve: venv
	$(BIN)/bodyformer serve

# helm and ghz (built with go install), hadolint and kubernetes-validate: chart, Dockerfile and load checks
deploy-tools: venv-train
	bash deploy/install-tools.sh
	bash bench/load/install-ghz.sh >/dev/null

# The full load test: REST (locust) and gRPC (ghz) against the real server; prints the table.
load-test: venv-train system-deps deploy-tools
	$(BIN)/python bench/load/run_load_test.py

# The README's image, docs/images/web-ui.png: the page on the default model, from the browser test that
# otherwise writes it to a temporary file (tests never write tracked files).
screenshot: venv-train system-deps
	BODYFORMER_SCREENSHOT=$(CURDIR)/docs/images/web-ui.png $(BIN)/pytest -q tests/web/test_web_ui.py -k readme_screenshot

# deploy/manifests/ from the Helm chart, for users without Helm
render:
	bash deploy/render.sh

# The image: docker where its daemon answers, else podman (with --format docker: an OCI image drops
# the HEALTHCHECK). Without a registry or an index (docs/deployment.md): WHEELHOUSE=DIR installs from
# the wheels `make wheelhouse` made, PYTHON_IMAGE=... names another base.
IMAGE ?= bodyformer:0.1.0
ENGINE ?= $(shell docker info >/dev/null 2>&1 && echo docker || echo podman)
image:
	$(ENGINE) build $(if $(filter podman,$(notdir $(ENGINE))),--format docker) \
	  $(if $(PYTHON_IMAGE),--build-arg PYTHON_IMAGE=$(PYTHON_IMAGE)) \
	  $(if $(WHEELHOUSE),--build-context wheelhouse=$(WHEELHOUSE)) --tag $(IMAGE) .

# The wheels the image's build installs, made here with this machine's pip set-up (Python 3.11)
wheelhouse:
	PYTHON=$(PYTHON) bash deploy/image/wheelhouse.sh $(or $(WHEELHOUSE),build/wheelhouse)

test: venv-train venv-blender web-deps system-deps deploy-tools
	$(BIN)/pytest $(PYTEST_ARGS)

clean:
	rm -rf $(VENV) $(BLENDER_VENV) .pytest_cache
