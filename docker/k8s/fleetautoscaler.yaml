# Keeps a buffer of Ready Feint servers above the allocated ones (Agones 1.38,
# autoscaling.agones.dev/v1 FleetAutoscaler, Buffer policy).
apiVersion: autoscaling.agones.dev/v1
kind: FleetAutoscaler
metadata:
  name: feint-autoscaler
spec:
  fleetName: feint
  policy:
    type: Buffer
    buffer:
      bufferSize: 2
      minReplicas: 2
      maxReplicas: 20
  sync:
    type: FixedInterval
    fixedInterval:
      seconds: 30
