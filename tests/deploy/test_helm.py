"""The Helm chart: lint, strict schema validation of its renders, the committed plain manifests,
and the shape the deployment relies on (probes, ports, drain, resources, scaling, store)."""
from __future__ import annotations

import base64
import json
import subprocess

import pytest

from deploykit import CHART, KUBERNETES_VERSION, MANIFESTS, ROOT, by_kind, documents, helm_template, tool

VARIANTS = {
    "defaults": [],
    "admin-token": ["--set", "adminToken.value=s3cret"],
    "existing-secret": ["--set", "adminToken.existingSecret=my-admin"],
    "pvc-created": ["--set", "modelStore.source=pvc"],
    "pvc-existing": ["--set", "modelStore.source=pvc", "--set", "modelStore.pvc.existingClaim=models"],
    "no-autoscaling": ["--set", "autoscaling.enabled=false", "--set", "podDisruptionBudget.enabled=false"],
    "service-monitor": ["--set", "metrics.serviceMonitor.enabled=true"],
    "live-streams-hpa": ["--set", "autoscaling.liveStreams.enabled=true"],
}


def deployment(docs: list[dict]) -> dict:
    (found,) = by_kind(docs, "Deployment")
    return found


def container(docs: list[dict]) -> dict:
    (found,) = deployment(docs)["spec"]["template"]["spec"]["containers"]
    return found


def test_helm_lint():
    result = subprocess.run([tool("helm"), "lint", "--strict", str(CHART), "--kube-version", KUBERNETES_VERSION],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize("variant", VARIANTS)
def test_render_passes_strict_schema_validation(variant):
    rendered = helm_template(*VARIANTS[variant])
    result = subprocess.run([tool("kubernetes-validate"), "--strict", "-k", KUBERNETES_VERSION, "-"],
                            input=rendered, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
    # Every resource was checked against a schema, except the Prometheus Operator's CRD.
    unchecked = [line for line in result.stdout.splitlines() + result.stderr.splitlines()
                 if "Couldn't find schema" in line and "ServiceMonitor" not in line]
    assert not unchecked, unchecked


def test_committed_manifests_are_a_fresh_render():
    assert MANIFESTS.read_text() == helm_template(), \
        "deploy/manifests/bodyformer.yaml is stale: run bash deploy/render.sh"


def test_deployment_probes_ports_and_drain():
    docs = documents(helm_template())
    spec = deployment(docs)["spec"]["template"]["spec"]
    main = container(docs)
    assert {p["name"]: p["containerPort"] for p in main["ports"]} == {"http": 8000, "grpc": 50051}
    assert main["startupProbe"]["httpGet"] == {"path": "/v2/health/ready", "port": "http"}
    assert main["livenessProbe"]["httpGet"] == {"path": "/v2/health/live", "port": "http"}
    assert main["readinessProbe"]["grpc"] == {"port": 50051}
    (config,) = by_kind(docs, "ConfigMap")
    env = config["data"]
    # The server listens where the probes and the Service look.
    assert env["BODYFORMER_PORT"] == "8000" and env["BODYFORMER_GRPC_PORT"] == "50051"
    # The kubelet waits out preStop, the HTTP drain and the gRPC drain (one after the other).
    drain = float(env["BODYFORMER_SHUTDOWN_GRACE_SECONDS"])
    pre_stop = float(main["lifecycle"]["preStop"]["exec"]["command"][1])
    assert spec["terminationGracePeriodSeconds"] > pre_stop + 2 * drain
    for kind in ("requests", "limits"):
        assert set(main["resources"][kind]) == {"cpu", "memory"}
    assert spec["securityContext"]["runAsNonRoot"] is True
    assert main["securityContext"]["readOnlyRootFilesystem"] is True
    assert {"name": "tmp", "mountPath": "/tmp"} in main["volumeMounts"]  # numba's cache (NUMBA_CACHE_DIR)


def test_service_ports_and_app_protocols():
    (service,) = by_kind(documents(helm_template()), "Service")
    ports = {p["name"]: p for p in service["spec"]["ports"]}
    assert ports["http"]["appProtocol"] == "http" and ports["http"]["targetPort"] == "http"
    assert ports["grpc"]["appProtocol"] == "grpc" and ports["grpc"]["targetPort"] == "grpc"


def test_scaling_disruption_and_scraping():
    docs = documents(helm_template())
    (hpa,) = by_kind(docs, "HorizontalPodAutoscaler")
    assert hpa["apiVersion"] == "autoscaling/v2"
    assert hpa["spec"]["scaleTargetRef"]["name"] == deployment(docs)["metadata"]["name"]
    assert "replicas" not in deployment(docs)["spec"]  # the HPA owns it
    assert [m["resource"]["name"] for m in hpa["spec"]["metrics"]] == ["cpu"]  # without the Prometheus adapter
    (on_streams,) = by_kind(documents(helm_template(*VARIANTS["live-streams-hpa"])), "HorizontalPodAutoscaler")
    cpu, streams = on_streams["spec"]["metrics"]  # CPU stays: the HPA scales to the larger of the two
    assert cpu["resource"]["name"] == "cpu"
    assert streams["pods"]["metric"]["name"] == "bodyformer_live_streams_open"  # the service's gauge
    assert streams["pods"]["target"] == {"type": "AverageValue", "averageValue": "12"}
    assert len(by_kind(docs, "PodDisruptionBudget")) == 1
    annotations = deployment(docs)["spec"]["template"]["metadata"]["annotations"]
    assert annotations["prometheus.io/scrape"] == "true"
    assert annotations["prometheus.io/port"] == "8000" and annotations["prometheus.io/path"] == "/metrics"
    assert not by_kind(docs, "ServiceMonitor")  # off by default
    (monitor,) = by_kind(documents(helm_template(*VARIANTS["service-monitor"])), "ServiceMonitor")
    assert monitor["spec"]["endpoints"][0]["port"] == "http"
    assert monitor["spec"]["endpoints"][0]["path"] == "/metrics"
    fixed = documents(helm_template(*VARIANTS["no-autoscaling"]))
    assert deployment(fixed)["spec"]["replicas"] == 2
    assert not by_kind(fixed, "HorizontalPodAutoscaler") and not by_kind(fixed, "PodDisruptionBudget")


def test_admin_token_secret():
    def token_ref(docs):
        (entry,) = [e for e in container(docs)["env"] if e["name"] == "BODYFORMER_ADMIN_TOKEN"]
        return entry["valueFrom"]["secretKeyRef"]

    # No token given: no Secret, and the reference is optional, so the variable stays unset
    # and repository control is disabled (never an empty token).
    docs = documents(helm_template())
    assert not by_kind(docs, "Secret")
    assert token_ref(docs)["optional"] is True
    docs = documents(helm_template(*VARIANTS["admin-token"]))
    (secret,) = by_kind(docs, "Secret")
    ref = token_ref(docs)
    assert secret["metadata"]["name"] == ref["name"]
    assert base64.b64decode(secret["data"][ref["key"]]).decode() == "s3cret"
    docs = documents(helm_template(*VARIANTS["existing-secret"]))
    assert not by_kind(docs, "Secret") and token_ref(docs)["name"] == "my-admin"
    # The token is never in the ConfigMap.
    (config,) = by_kind(docs, "ConfigMap")
    assert "BODYFORMER_ADMIN_TOKEN" not in config["data"]


def test_model_store_from_image_or_pvc():
    docs = documents(helm_template())
    assert not by_kind(docs, "PersistentVolumeClaim")
    assert all(m["name"] != "model-store" for m in container(docs)["volumeMounts"])

    docs = documents(helm_template(*VARIANTS["pvc-created"]))
    (claim,) = by_kind(docs, "PersistentVolumeClaim")
    (config,) = by_kind(docs, "ConfigMap")
    (mount,) = [m for m in container(docs)["volumeMounts"] if m["name"] == "model-store"]
    assert mount["mountPath"] == config["data"]["BODYFORMER_MODEL_STORE"] == "/models"
    volumes = {v["name"]: v for v in deployment(docs)["spec"]["template"]["spec"]["volumes"]}
    assert volumes["model-store"]["persistentVolumeClaim"]["claimName"] == claim["metadata"]["name"]

    docs = documents(helm_template(*VARIANTS["pvc-existing"]))
    assert not by_kind(docs, "PersistentVolumeClaim")
    volumes = {v["name"]: v for v in deployment(docs)["spec"]["template"]["spec"]["volumes"]}
    assert volumes["model-store"]["persistentVolumeClaim"]["claimName"] == "models"

    bad = subprocess.run([tool("helm"), "template", "bodyformer", str(CHART), "--kube-version", KUBERNETES_VERSION,
                          "--set", "modelStore.source=s3"], capture_output=True, text=True, timeout=120)
    assert bad.returncode != 0 and "image or pvc" in bad.stderr


def test_kserve_example():
    """The KServe example: one container port (HTTP 8000), OIP health paths, the same image."""
    (isvc,) = documents((ROOT / "deploy" / "kserve" / "inferenceservice.yaml").read_text())
    assert isvc["apiVersion"] == "serving.kserve.io/v1beta1" and isvc["kind"] == "InferenceService"
    (main,) = isvc["spec"]["predictor"]["containers"]
    assert main["image"] == container(documents(helm_template()))["image"]
    assert main["ports"] == [{"containerPort": 8000, "protocol": "TCP"}]
    assert main["readinessProbe"]["httpGet"] == {"path": "/v2/health/ready", "port": 8000}
    assert main["livenessProbe"]["httpGet"] == {"path": "/v2/health/live", "port": 8000}
    # KServe's predictor is a pod spec plus its own fields: check that part as a Pod, strictly.
    predictor = {k: v for k, v in isvc["spec"]["predictor"].items() if k not in ("minReplicas", "maxReplicas")}
    pod = {"apiVersion": "v1", "kind": "Pod", "metadata": {"name": "bodyformer"}, "spec": predictor}
    result = subprocess.run([tool("kubernetes-validate"), "--strict", "-k", KUBERNETES_VERSION, "-"],
                            input=json.dumps(pod), capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
