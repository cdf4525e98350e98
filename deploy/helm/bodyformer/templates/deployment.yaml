{{- if not (has .Values.modelStore.source (list "image" "pvc")) }}
{{- fail "modelStore.source must be image or pvc" }}
{{- end }}
apiVersion: apps/v1
kind: Deployment
metadata:
  name: {{ include "bodyformer.fullname" . }}
  labels:
    {{- include "bodyformer.labels" . | nindent 4 }}
spec:
  {{- if not .Values.autoscaling.enabled }}
  replicas: {{ .Values.replicaCount }}
  {{- end }}
  selector:
    matchLabels:
      {{- include "bodyformer.selectorLabels" . | nindent 6 }}
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        {{- include "bodyformer.selectorLabels" . | nindent 8 }}
        {{- with .Values.podLabels }}
        {{- toYaml . | nindent 8 }}
        {{- end }}
      annotations:
        # A changed ConfigMap or Secret rolls the pods (env is read once, at start).
        checksum/config: {{ include (print $.Template.BasePath "/configmap.yaml") . | sha256sum }}
        checksum/secret: {{ include (print $.Template.BasePath "/secret.yaml") . | sha256sum }}
        {{- if .Values.metrics.annotations }}
        prometheus.io/scrape: "true"
        prometheus.io/port: {{ .Values.ports.http | quote }}
        prometheus.io/path: /metrics
        {{- end }}
        {{- with .Values.podAnnotations }}
        {{- toYaml . | nindent 8 }}
        {{- end }}
    spec:
      {{- with .Values.imagePullSecrets }}
      imagePullSecrets:
        {{- toYaml . | nindent 8 }}
      {{- end }}
      automountServiceAccountToken: false  # the service never talks to the API server
      terminationGracePeriodSeconds: {{ include "bodyformer.terminationGracePeriodSeconds" . }}
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001  # the image's user
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: bodyformer
          image: {{ include "bodyformer.image" . }}
          imagePullPolicy: {{ .Values.image.pullPolicy }}
          args: [serve]
          ports:
            - name: http
              containerPort: {{ .Values.ports.http }}
              protocol: TCP
            - name: grpc
              containerPort: {{ .Values.ports.grpc }}
              protocol: TCP
          envFrom:
            - configMapRef:
                name: {{ include "bodyformer.fullname" . }}
          env:
            # optional: without the Secret the variable stays unset and repository control
            # is disabled (an empty value would not be safe).
            - name: BODYFORMER_ADMIN_TOKEN
              valueFrom:
                secretKeyRef:
                  name: {{ include "bodyformer.adminSecretName" . }}
                  key: {{ .Values.adminToken.key }}
                  optional: true
          # Models load in the background after the server starts: live at once, ready when the
          # default model is loaded. The startup probe holds the other two off until then.
          startupProbe:
            httpGet:
              path: /v2/health/ready
              port: http
            periodSeconds: {{ .Values.probes.startup.periodSeconds }}
            failureThreshold: {{ .Values.probes.startup.failureThreshold }}
            timeoutSeconds: {{ .Values.probes.startup.timeoutSeconds }}
          livenessProbe:
            httpGet:
              path: /v2/health/live
              port: http
            periodSeconds: {{ .Values.probes.liveness.periodSeconds }}
            failureThreshold: {{ .Values.probes.liveness.failureThreshold }}
            timeoutSeconds: {{ .Values.probes.liveness.timeoutSeconds }}
          # grpc.health.v1.Health, overall service (""): NOT_SERVING while draining. gRPC
          # probes take a port number only, not a name.
          readinessProbe:
            grpc:
              port: {{ .Values.ports.grpc }}
            periodSeconds: {{ .Values.probes.readiness.periodSeconds }}
            failureThreshold: {{ .Values.probes.readiness.failureThreshold }}
            timeoutSeconds: {{ .Values.probes.readiness.timeoutSeconds }}
          lifecycle:
            preStop:
              exec:
                command: [sleep, {{ .Values.shutdown.preStopSleepSeconds | quote }}]
          resources:
            {{- toYaml .Values.resources | nindent 12 }}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
            {{- if eq .Values.modelStore.source "pvc" }}
            - name: model-store
              mountPath: {{ .Values.modelStore.path }}
              readOnly: {{ .Values.modelStore.pvc.readOnly }}
            {{- end }}
      volumes:
        # the one writable place (numba's cache, temporary files); the root file system is read-only
        - name: tmp
          emptyDir:
            sizeLimit: 256Mi
        {{- if eq .Values.modelStore.source "pvc" }}
        - name: model-store
          persistentVolumeClaim:
            claimName: {{ include "bodyformer.pvcName" . }}
            readOnly: {{ .Values.modelStore.pvc.readOnly }}
        {{- end }}
      {{- with .Values.nodeSelector }}
      nodeSelector:
        {{- toYaml . | nindent 8 }}
      {{- end }}
      {{- with .Values.affinity }}
      affinity:
        {{- toYaml . | nindent 8 }}
      {{- end }}
      {{- with .Values.tolerations }}
      tolerations:
        {{- toYaml . | nindent 8 }}
      {{- end }}
      {{- with .Values.topologySpreadConstraints }}
      topologySpreadConstraints:
        {{- toYaml . | nindent 8 }}
      {{- end }}
