apiVersion: apps/v1
kind: Deployment
metadata:
  name: shellseg-server
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: shellseg-server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: shellseg-server
        app.kubernetes.io/part-of: shellseg
      annotations:
        # For a Prometheus that discovers pods by annotation; with the
        # Prometheus Operator use servicemonitor.yaml instead.
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: "/metrics"
    spec:
      # Drain (SHELLSEG_DRAIN_GRACE = 50s) + the preStop pause + margin.
      terminationGracePeriodSeconds: 65
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: shellseg-server
          image: shellseg-server:0.1.0
          imagePullPolicy: IfNotPresent
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: metrics
              containerPort: 9464
              protocol: TCP
          envFrom:
            - configMapRef:
                name: shellseg-server
          env:
            # One worker process per CPU of the limit: each job is single-threaded
            # CPU work, more workers than cores only adds latency.
            - name: SHELLSEG_WORKERS
              valueFrom:
                resourceFieldRef:
                  containerName: shellseg-server
                  resource: limits.cpu
                  divisor: "1"
          resources:
            requests:
              cpu: "2"
              memory: 3Gi
            limits:
              cpu: "2"
              # Worker processes share this limit; a worker the kernel OOM-kills
              # fails only its own job (INTERNAL, "killed by signal 9") and is
              # replaced.
              memory: 6Gi
          # gRPC health checking (grpc.health.v1). The server reports NOT_SERVING
          # while it drains, so readiness drops before it stops listening.
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            failureThreshold: 1
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          lifecycle:
            preStop:
              # Give the endpoints controller a moment to take the pod out of the
              # Service before SIGTERM starts the drain.
              exec:
                command: ["/bin/sleep", "5"]
          securityContext:
            allowPrivilegeEscalation: false
            # Stateless: nothing is written to disk.
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
