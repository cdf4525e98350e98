apiVersion: v2
name: bodyformer
description: BodyFormer gesture service (speech in, 3D body gestures out) over REST and gRPC
type: application
version: 0.1.0
appVersion: "0.1.0"
kubeVersion: ">=1.27.0-0"  # the native gRPC readiness probe is GA from 1.27
keywords: [gesture, animation, speech, inference, onnx]
