apiVersion: v1
kind: ConfigMap
metadata:
  name: {{ include "bodyformer.fullname" . }}
  labels:
    {{- include "bodyformer.labels" . | nindent 4 }}
data:
  # Fixed by the chart: the ports the probes and the Service use, the store path, the drain.
  BODYFORMER_HOST: "0.0.0.0"
  BODYFORMER_PORT: {{ .Values.ports.http | quote }}
  BODYFORMER_GRPC_PORT: {{ .Values.ports.grpc | quote }}
  BODYFORMER_MODEL_STORE: {{ .Values.modelStore.path | quote }}
  BODYFORMER_SHUTDOWN_GRACE_SECONDS: {{ .Values.shutdown.drainSeconds | quote }}
  {{- range $key, $value := .Values.settings }}
  {{ printf "BODYFORMER_%s" (upper $key) }}: {{ $value | toString | quote }}
  {{- end }}
