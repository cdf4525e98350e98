---
# Source: bodyformer/templates/pdb.yaml
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: bodyformer
  labels:
    helm.sh/chart: bodyformer-0.1.0
    app.kubernetes.io/name: bodyformer
    app.kubernetes.io/instance: bodyformer
    app.kubernetes.io/version: "0.1.0"
    app.kubernetes.io/managed-by: Helm
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: bodyformer
      app.kubernetes.io/instance: bodyformer
---
# Source: bodyformer/templates/configmap.yaml
apiVersion: v1
kind: ConfigMap
metadata:
  name: bodyformer
  labels:
    helm.sh/chart: bodyformer-0.1.0
    app.kubernetes.io/name: bodyformer
    app.kubernetes.io/instance: bodyformer
    app.kubernetes.io/version: "0.1.0"
    app.kubernetes.io/managed-by: Helm
data:
  # Fixed by the chart: the ports the probes and the Service use, the store path, the drain.
  BODYFORMER_HOST: "0.0.0.0"
  BODYFORMER_PORT: "8000"
  BODYFORMER_GRPC_PORT: "50051"
  BODYFORMER_MODEL_STORE: "/models"
  BODYFORMER_SHUTDOWN_GRACE_SECONDS: "30"
  BODYFORMER_INFERENCE_THREADS: "2"
  BODYFORMER_LOG_LEVEL: "INFO"
  BODYFORMER_MAX_AUDIO_SECONDS: "120"
  BODYFORMER_MAX_CONCURRENT_GENERATIONS: "4"
  BODYFORMER_MAX_NUM_SAMPLES: "8"
  BODYFORMER_ONNX_THREADS: "1"
  BODYFORMER_REQUEST_TIMEOUT_SECONDS: "120"
---
# Source: bodyformer/templates/service.yaml
apiVersion: v1
kind: Service
metadata:
  name: bodyformer
  labels:
    helm.sh/chart: bodyformer-0.1.0
    app.kubernetes.io/name: bodyformer
    app.kubernetes.io/instance: bodyformer
    app.kubernetes.io/version: "0.1.0"
    app.kubernetes.io/managed-by: Helm
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: bodyformer
    app.kubernetes.io/instance: bodyformer
  ports:
    - name: http
      port: 8000
      targetPort: http
      protocol: TCP
      appProtocol: http
    # appProtocol tells meshes and gateways to speak HTTP/2 (gRPC) to this port.
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
---
# Source: bodyformer/templates/deployment.yaml
apiVersion: apps/v1
kind: Deployment
metadata:
  name: bodyformer
  labels:
    helm.sh/chart: bodyformer-0.1.0
    app.kubernetes.io/name: bodyformer
    app.kubernetes.io/instance: bodyformer
    app.kubernetes.io/version: "0.1.0"
    app.kubernetes.io/managed-by: Helm
spec:
  selector:
    matchLabels:
      app.kubernetes.io/name: bodyformer
      app.kubernetes.io/instance: bodyformer
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: bodyformer
        app.kubernetes.io/instance: bodyformer
      annotations:
        # A changed ConfigMap or Secret rolls the pods (env is read once, at start).
        checksum/config: 9eac319f04f4e11bebb681a6a77afee3e4e153e77a6f57e21d43acae2d1018d1
        checksum/secret: 01ba4719c80b6fe911b091a7c05124b64eeece964e09c058ef8f9805daca546b
        prometheus.io/scrape: "true"
        prometheus.io/port: "8000"
        prometheus.io/path: /metrics
    spec:
      automountServiceAccountToken: false  # the service never talks to the API server
      terminationGracePeriodSeconds: 75
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001  # the image's user
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: bodyformer
          image: bodyformer:0.1.0
          imagePullPolicy: IfNotPresent
          args: [serve]
          ports:
            - name: http
              containerPort: 8000
              protocol: TCP
            - name: grpc
              containerPort: 50051
              protocol: TCP
          envFrom:
            - configMapRef:
                name: bodyformer
          env:
            # optional: without the Secret the variable stays unset and repository control
            # is disabled (an empty value would not be safe).
            - name: BODYFORMER_ADMIN_TOKEN
              valueFrom:
                secretKeyRef:
                  name: bodyformer-admin
                  key: admin-token
                  optional: true
          # Models load in the background after the server starts: live at once, ready when the
          # default model is loaded. The startup probe holds the other two off until then.
          startupProbe:
            httpGet:
              path: /v2/health/ready
              port: http
            periodSeconds: 5
            failureThreshold: 60
            timeoutSeconds: 3
          livenessProbe:
            httpGet:
              path: /v2/health/live
              port: http
            periodSeconds: 10
            failureThreshold: 3
            timeoutSeconds: 3
          # grpc.health.v1.Health, overall service (""): NOT_SERVING while draining. gRPC
          # probes take a port number only, not a name.
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            failureThreshold: 2
            timeoutSeconds: 3
          lifecycle:
            preStop:
              exec:
                command: [sleep, "5"]
          resources:
            limits:
              cpu: "2"
              memory: 1Gi
            requests:
              cpu: "2"
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        # the one writable place (numba's cache, temporary files); the root file system is read-only
        - name: tmp
          emptyDir:
            sizeLimit: 256Mi
---
# Source: bodyformer/templates/hpa.yaml
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: bodyformer
  labels:
    helm.sh/chart: bodyformer-0.1.0
    app.kubernetes.io/name: bodyformer
    app.kubernetes.io/instance: bodyformer
    app.kubernetes.io/version: "0.1.0"
    app.kubernetes.io/managed-by: Helm
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: bodyformer
  minReplicas: 2
  maxReplicas: 10
  metrics:
    # Inference is CPU-bound (onnxruntime), so CPU utilisation tracks load.
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    # Scale down slowly: a replica that goes away drains its streams first.
    scaleDown:
      stabilizationWindowSeconds: 300
