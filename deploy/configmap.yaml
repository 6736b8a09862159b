# Server settings as environment variables (every shellseg-server flag has a
# SHELLSEG_<FLAG> variable; see docs/SERVICE.md). SHELLSEG_WORKERS is not set
# here: the Deployment derives it from the container's CPU limit.
apiVersion: v1
kind: ConfigMap
metadata:
  name: shellseg-server
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
data:
  SHELLSEG_LISTEN: "0.0.0.0:50051"
  SHELLSEG_METRICS_LISTEN: "0.0.0.0:9464"
  # Calls that may wait for a worker beyond the running ones; more are refused
  # with RESOURCE_EXHAUSTED at once (clients retry, ideally on another replica).
  SHELLSEG_QUEUE_LENGTH: "8"
  # Largest STEP file accepted. Memory bound per pod is roughly
  # (workers + queue_length) x this, plus what OCCT needs for the parts running.
  SHELLSEG_MAX_STEP_BYTES: "268435456"
  SHELLSEG_JOB_TIME_LIMIT: "300s"
  # Keep below terminationGracePeriodSeconds in deployment.yaml.
  SHELLSEG_DRAIN_GRACE: "50s"
  SHELLSEG_WORKER_MAX_JOBS: "100"
  SHELLSEG_LOG_LEVEL: "info"
