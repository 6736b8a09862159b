# Scale on CPU: a busy worker is one busy core, so CPU utilisation tracks
# shellseg_busy_workers / shellseg_workers. With prometheus-adapter installed,
# scaling on the queue (shellseg_admitted_calls per pod) reacts before calls are
# refused; that metric is listed below, commented out.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: shellseg-server
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: shellseg-server
  minReplicas: 2
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
    # - type: Pods
    #   pods:
    #     metric:
    #       name: shellseg_admitted_calls
    #     target:
    #       type: AverageValue
    #       averageValue: "3"
  behavior:
    scaleDown:
      # Jobs run for seconds to minutes; do not flap.
      stabilizationWindowSeconds: 300
