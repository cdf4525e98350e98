{{- if .Values.autoscaling.enabled }}
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: {{ include "bodyformer.fullname" . }}
  labels:
    {{- include "bodyformer.labels" . | nindent 4 }}
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: {{ include "bodyformer.fullname" . }}
  minReplicas: {{ .Values.autoscaling.minReplicas }}
  maxReplicas: {{ .Values.autoscaling.maxReplicas }}
  metrics:
    # Inference is CPU-bound (onnxruntime), so CPU utilisation tracks load.
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: {{ .Values.autoscaling.targetCPUUtilizationPercentage }}
    {{- with .Values.autoscaling.liveStreams }}
    {{- if .enabled }}
    # Live streams hold a replica's cores for minutes: scale on the open ones (the service's gauge,
    # served by the Prometheus adapter as a pods metric; docs/deployment.md), before the slots are full.
    # The HPA takes the larger replica count of the two metrics, so CPU still scales request load.
    - type: Pods
      pods:
        metric:
          name: {{ .metric }}
        target:
          type: AverageValue
          averageValue: {{ .averageValue | quote }}
    {{- end }}
    {{- end }}
  behavior:
    # Scale down slowly: a replica that goes away drains its streams first.
    scaleDown:
      stabilizationWindowSeconds: 300
{{- end }}
