{{- define "bodyformer.name" -}}
{{- default .Chart.Name .Values.nameOverride | trunc 63 | trimSuffix "-" }}
{{- end }}

{{- define "bodyformer.fullname" -}}
{{- if .Values.fullnameOverride }}
{{- .Values.fullnameOverride | trunc 63 | trimSuffix "-" }}
{{- else }}
{{- $name := default .Chart.Name .Values.nameOverride }}
{{- if contains $name .Release.Name }}
{{- .Release.Name | trunc 63 | trimSuffix "-" }}
{{- else }}
{{- printf "%s-%s" .Release.Name $name | trunc 63 | trimSuffix "-" }}
{{- end }}
{{- end }}
{{- end }}

{{- define "bodyformer.selectorLabels" -}}
app.kubernetes.io/name: {{ include "bodyformer.name" . }}
app.kubernetes.io/instance: {{ .Release.Name }}
{{- end }}

{{- define "bodyformer.labels" -}}
helm.sh/chart: {{ printf "%s-%s" .Chart.Name .Chart.Version | replace "+" "_" | trunc 63 | trimSuffix "-" }}
{{ include "bodyformer.selectorLabels" . }}
app.kubernetes.io/version: {{ .Chart.AppVersion | quote }}
app.kubernetes.io/managed-by: {{ .Release.Service }}
{{- end }}

{{- define "bodyformer.image" -}}
{{- printf "%s:%s" .Values.image.repository (default .Chart.AppVersion .Values.image.tag) }}
{{- end }}

{{/* The Secret holding the admin token: the user's, or the chart's own. */}}
{{- define "bodyformer.adminSecretName" -}}
{{- default (printf "%s-admin" (include "bodyformer.fullname" .)) .Values.adminToken.existingSecret }}
{{- end }}

{{/* preStop sleep + HTTP drain + gRPC drain (they run one after the other) + 10 s to close. */}}
{{- define "bodyformer.terminationGracePeriodSeconds" -}}
{{- add (int .Values.shutdown.preStopSleepSeconds) (mul 2 (int .Values.shutdown.drainSeconds)) 10 }}
{{- end }}

{{- define "bodyformer.pvcName" -}}
{{- default (printf "%s-models" (include "bodyformer.fullname" .)) .Values.modelStore.pvc.existingClaim }}
{{- end }}
