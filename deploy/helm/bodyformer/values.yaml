# BodyFormer gesture service. Every setting of `bodyformer serve` is an environment variable
# BODYFORMER_<SETTING> (service/settings.py); `settings` below becomes the ConfigMap.

image:
  repository: bodyformer  # push the Dockerfile's image to your registry and name it here
  tag: ""                 # default: the chart's appVersion
  pullPolicy: IfNotPresent
imagePullSecrets: []

nameOverride: ""
fullnameOverride: ""

# Ignored while autoscaling.enabled (the HorizontalPodAutoscaler owns the replica count).
replicaCount: 2

# Container ports. gRPC probes need a number, not a port name, so the chart writes this one in.
ports:
  http: 8000
  grpc: 50051

service:
  type: ClusterIP
  httpPort: 8000
  grpcPort: 50051
  annotations: {}

# Server settings, as BODYFORMER_<KEY upper-cased> in a ConfigMap. Ports, the model store path
# and the drain time are set from the values below them, not here.
settings:
  log_level: INFO
  # Threads: inference_threads x onnx_threads should match the CPU limit below.
  inference_threads: 2
  onnx_threads: 1
  max_concurrent_generations: 4
  max_audio_seconds: 120
  max_num_samples: 8
  request_timeout_seconds: 120
  # default_model: ""   # the model "default" stands for; unset: the only/first model

# Repository control (/v2/repository/...) needs a Bearer token. Unset (both empty): the chart
# makes no Secret, the variable stays unset and repository control is disabled.
adminToken:
  value: ""           # the chart makes the Secret <fullname>-admin holding it
  existingSecret: ""  # or: a Secret you made, with the key below
  key: admin-token

# Where the models come from.
#   image: the store baked into the image (the default model)
#   pvc:   a PersistentVolumeClaim mounted over it; it must hold text-encoders/ as well as the
#          <name>/<version>/ directories. ReadOnlyMany (or ReadWriteMany) to share it between replicas.
modelStore:
  source: image
  path: /models
  pvc:
    existingClaim: ""   # use this claim; empty: the chart makes one (below)
    size: 2Gi
    storageClassName: ""
    accessModes: [ReadOnlyMany]
    readOnly: true

# SIGTERM: readiness goes false, HTTP requests in flight get drainSeconds, then gRPC calls and
# streams get drainSeconds more. preStopSleepSeconds first lets Endpoints and load balancers
# drop the pod before it stops accepting. terminationGracePeriodSeconds is derived from these
# (preStop + 2 x drain + 10 s to close the models), so the kubelet never kills a draining pod.
shutdown:
  drainSeconds: 30
  preStopSleepSeconds: 5

probes:
  # Readiness once at start (models load in the background; this waits up to 5 minutes),
  # then liveness over HTTP and readiness over the gRPC health service.
  startup:
    periodSeconds: 5
    failureThreshold: 60
    timeoutSeconds: 3
  liveness:
    periodSeconds: 10
    failureThreshold: 3
    timeoutSeconds: 3
  readiness:
    periodSeconds: 5
    failureThreshold: 2
    timeoutSeconds: 3

# Sized from `make load-test` on the default model (2 inference threads x 1 onnxruntime thread
# keep 2 cores busy; server RSS peaked at 414 MiB under 2x overload, so 1 GiB leaves room for a
# second model version during a reload). Requests equal limits (Guaranteed QoS) so latency does
# not depend on the neighbours. A larger model or more inference threads needs more of both.
resources:
  requests:
    cpu: "2"
    memory: 1Gi
  limits:
    cpu: "2"
    memory: 1Gi

autoscaling:
  enabled: true
  minReplicas: 2
  maxReplicas: 10
  targetCPUUtilizationPercentage: 70
  # Scale on the live streams open a replica (bodyformer_live_streams_open), through the Prometheus
  # adapter (docs/deployment.md has its rule), beside CPU. Off by default: without the adapter the metric
  # cannot be read, and the HPA then never scales down. averageValue: streams a replica, a share of its
  # max_live_streams (bodyformer_live_streams_limit) below the limit, so new replicas are up before it.
  liveStreams:
    enabled: false
    metric: bodyformer_live_streams_open
    averageValue: 12

podDisruptionBudget:
  enabled: true
  maxUnavailable: 1

metrics:
  # prometheus.io/* annotations on the pods, for annotation-based scraping
  annotations: true
  serviceMonitor:
    enabled: false  # needs the Prometheus Operator's CRDs
    interval: 30s
    scrapeTimeout: 10s
    labels: {}

podAnnotations: {}
podLabels: {}
nodeSelector: {}
tolerations: []
affinity: {}
topologySpreadConstraints: []
