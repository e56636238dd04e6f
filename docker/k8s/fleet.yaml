# A fleet of Feint game servers (Agones 1.38, agones.dev/v1 Fleet). One game server is one
# feint-server process hosting one room (one match); Agones keeps `replicas` of them Ready.
apiVersion: agones.dev/v1
kind: Fleet
metadata:
  name: feint
  labels:
    app.kubernetes.io/name: feint-server
spec:
  replicas: 2
  scheduling: Packed
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 25%
      maxUnavailable: 25%
  template:
    metadata:
      labels:
        app.kubernetes.io/name: feint-server
        feint.dev/scenario: arena_crowd
    spec:
      container: feint-server
      ports:
        # HTTP (page, /healthz, /metrics) and the WebSocket /ws share this one TCP port; Agones
        # maps a dynamic host port to it and publishes it in the GameServer's status.
        - name: game
          portPolicy: Dynamic
          containerPort: 7777
          protocol: TCP
      # The server pings POST /health every 2 s (FEINT_AGONES_HEALTH_PERIOD_S below); Agones
      # marks it Unhealthy after 3 missed 5 s periods.
      health:
        disabled: false
        initialDelaySeconds: 10
        periodSeconds: 5
        failureThreshold: 3
      sdkServer:
        logLevel: Info
        grpcPort: 9357
        httpPort: 9358
      # Player tracking is an alpha feature (feature gate PlayerTracking=true); without the gate
      # the server's /alpha/player calls are refused and dropped, and the "feint-players" label
      # still carries the count.
      players:
        initialCapacity: 64
      eviction:
        safe: OnUpgrade
      template:
        spec:
          terminationGracePeriodSeconds: 15
          containers:
            - name: feint-server
              image: feint-server:0.1.0
              args: ["--port", "7777", "--scenario", "arena_crowd"]
              env:
                - name: FEINT_PORT
                  value: "7777"
                - name: FEINT_AGONES_HEALTH_PERIOD_S
                  value: "2"
                - name: FEINT_AGONES_SHUTDOWN_AT_END
                  value: "1"
              # Sized from our benchmarks: about one core and 512 MiB per server for a few
              # hundred avatars (the planner's node budget scales down under load, not up).
              resources:
                requests:
                  cpu: "1"
                  memory: 512Mi
                limits:
                  cpu: "2"
                  memory: 1Gi
              readinessProbe:
                httpGet:
                  path: /readyz
                  port: 7777
                periodSeconds: 5
