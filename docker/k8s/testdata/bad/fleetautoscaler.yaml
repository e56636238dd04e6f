# A FleetAutoscaler without its policy (required).
apiVersion: autoscaling.agones.dev/v1
kind: FleetAutoscaler
metadata:
  name: feint-autoscaler
spec:
  fleetName: feint
