# Allocates one Ready Feint server for a match (Agones 1.38, allocation.agones.dev/v1
# GameServerAllocation). `kubectl create -f` it; the answer's status holds the address and port.
apiVersion: allocation.agones.dev/v1
kind: GameServerAllocation
metadata:
  generateName: feint-match-
spec:
  selectors:
    - matchLabels:
        agones.dev/fleet: feint
        feint.dev/scenario: arena_crowd
      gameServerState: Ready
  scheduling: Packed
  metadata:
    labels:
      feint.dev/match: example
