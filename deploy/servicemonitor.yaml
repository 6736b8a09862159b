# Prometheus Operator scrape configuration (the pod annotations in
# deployment.yaml serve annotation-based discovery instead).
apiVersion: monitoring.coreos.com/v1
kind: ServiceMonitor
metadata:
  name: shellseg-server
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
spec:
  selector:
    matchLabels:
      app.kubernetes.io/name: shellseg-server
  endpoints:
    - port: metrics
      path: /metrics
      interval: 15s
