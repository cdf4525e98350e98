{{- if and .Values.adminToken.value (not .Values.adminToken.existingSecret) }}
apiVersion: v1
kind: Secret
metadata:
  name: {{ include "bodyformer.adminSecretName" . }}
  labels:
    {{- include "bodyformer.labels" . | nindent 4 }}
type: Opaque
data:
  {{ .Values.adminToken.key }}: {{ .Values.adminToken.value | b64enc | quote }}
{{- end }}
