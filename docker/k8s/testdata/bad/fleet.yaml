# A broken fleet for the checker's own test: a misspelt field and a protocol Agones lacks.
apiVersion: agones.dev/v1
kind: Fleet
metadata:
  name: feint
spec:
  template:
    spec:
      ports:
        - name: game
          containerPort: 7777
          protocol: SCTP
      helth:
        periodSeconds: 5
      template:
        spec:
          containers:
            - name: feint-server
              image: feint-server:0.1.0
