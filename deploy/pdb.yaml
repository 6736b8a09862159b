# Voluntary disruptions (node drains) take one pod at a time; each drains its
# in-flight jobs on SIGTERM.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: shellseg-server
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: shellseg-server
