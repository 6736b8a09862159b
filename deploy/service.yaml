# gRPC keeps one HTTP/2 connection per client, so an L4 ClusterIP pins a client to
# one pod. Clients that want per-call balancing use the headless Service below
# with the "dns:///shellseg-server-headless:50051" target and round_robin, or a
# service mesh / L7 proxy in front of the ClusterIP one.
apiVersion: v1
kind: Service
metadata:
  name: shellseg-server
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: shellseg-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
    - name: metrics
      port: 9464
      targetPort: metrics
      appProtocol: http
---
apiVersion: v1
kind: Service
metadata:
  name: shellseg-server-headless
  labels:
    app.kubernetes.io/name: shellseg-server
    app.kubernetes.io/part-of: shellseg
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: shellseg-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
