# BodyFormer on KServe: a custom predictor container running the same image as the Helm chart.
#
# KServe routes one port per container. This example exposes HTTP 8000: the REST API, and
# the health paths KServe and Knative probe are the Open Inference Protocol's
# (/v2/health/live, /v2/health/ready, /v2/models/{model}/ready), which the server serves.
#
# gRPC (50051) is not reachable through this InferenceService. gRPC clients either
#   - use the Helm chart (deploy/helm/bodyformer), whose Service exposes both ports, or
#   - deploy a second InferenceService from this file with the container port changed to
#     `- name: h2c` / `containerPort: 50051`: KServe then routes HTTP/2 (gRPC) to that port
#     instead, and that service speaks gRPC only.
#
#   kubectl apply -n <namespace> -f deploy/kserve/inferenceservice.yaml
#   curl -H "Host: <isvc host>" http://<ingress>/v2/health/ready
apiVersion: serving.kserve.io/v1beta1
kind: InferenceService
metadata:
  name: bodyformer
  annotations:
    # Serverless (Knative) is KServe's default; RawDeployment gives a plain Deployment + HPA,
    # which suits long gRPC/HTTP streams better. Remove for Serverless.
    serving.kserve.io/deploymentMode: RawDeployment
    prometheus.io/scrape: "true"
    prometheus.io/port: "8000"
    prometheus.io/path: /metrics
spec:
  predictor:
    minReplicas: 1
    maxReplicas: 4
    # Requests in flight get drain time on SIGTERM (readiness goes false first): the grace
    # period covers the HTTP and the gRPC drain, one after the other, plus closing.
    terminationGracePeriodSeconds: 75
    containers:
      - name: kserve-container
        image: bodyformer:0.1.0  # the Dockerfile's image, from your registry
        args: [serve]
        ports:
          - containerPort: 8000
            protocol: TCP
        env:
          - name: BODYFORMER_PORT
            value: "8000"
          - name: BODYFORMER_SHUTDOWN_GRACE_SECONDS
            value: "30"
          # The model store baked into the image; to use KServe's storage initializer instead,
          # add `storageUri:` to this predictor and set BODYFORMER_MODEL_STORE=/mnt/models
          # (the store must hold text-encoders/ and <name>/<version>/).
          - name: BODYFORMER_MODEL_STORE
            value: /models
          # Repository control stays disabled unless a token is given:
          # - name: BODYFORMER_ADMIN_TOKEN
          #   valueFrom: {secretKeyRef: {name: bodyformer-admin, key: admin-token}}
        readinessProbe:
          httpGet:
            path: /v2/health/ready
            port: 8000
          periodSeconds: 5
        livenessProbe:
          httpGet:
            path: /v2/health/live
            port: 8000
          periodSeconds: 10
        resources:
          # PLACEHOLDERS until the load tests give measured figures (as in the Helm chart)
          requests:
            cpu: "2"
            memory: 2Gi
          limits:
            cpu: "2"
            memory: 2Gi
        securityContext:
          runAsNonRoot: true
          runAsUser: 10001
          allowPrivilegeEscalation: false
