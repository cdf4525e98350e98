{{- if and (eq .Values.modelStore.source "pvc") (not .Values.modelStore.pvc.existingClaim) }}
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: {{ include "bodyformer.pvcName" . }}
  labels:
    {{- include "bodyformer.labels" . | nindent 4 }}
  annotations:
    helm.sh/resource-policy: keep  # the models outlive an uninstall
spec:
  accessModes:
    {{- toYaml .Values.modelStore.pvc.accessModes | nindent 4 }}
  {{- with .Values.modelStore.pvc.storageClassName }}
  storageClassName: {{ . }}
  {{- end }}
  resources:
    requests:
      storage: {{ .Values.modelStore.pvc.size }}
{{- end }}
