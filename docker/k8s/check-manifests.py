#!/usr/bin/env python3
"""Checks the Agones manifests in this folder against the field lists of the Agones 1.38 CRDs
(agones.dev/v1 Fleet, autoscaling.agones.dev/v1 FleetAutoscaler, allocation.agones.dev/v1
GameServerAllocation; the fields are those of install/helm/agones/templates/crds/ in that
release, restated below), then against the server: the port the image exposes, a health period
the server's ping beats, resource requests, and names that refer to each other.
Prints one line per problem (file, path, what) and exits 1 on any. Usage: check-manifests.py [DIR]"""
import os
import re
import sys

import yaml

AGONES_VERSION = "1.38"

# A field list: a dict of field -> type (a leading "!" marks a required field), a list [type]
# for arrays, a tuple ("enum", ...) for closed strings, or one of the scalar names below.
# "map" is string -> string (labels, annotations); "object" is a Kubernetes type Agones embeds
# and does not restate (checked only for being a mapping).
SCALARS = {
    "str": lambda v: isinstance(v, str),
    "int": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "bool": lambda v: isinstance(v, bool),
    "intorstr": lambda v: isinstance(v, (int, str)) and not isinstance(v, bool),
    "map": lambda v: isinstance(v, dict) and all(isinstance(x, str) for x in v.values()),
    "object": lambda v: isinstance(v, dict),
}

OBJECT_META = {"name": "str", "generateName": "str", "namespace": "str", "labels": "map",
               "annotations": "map"}
CONTAINER = {"!name": "str", "image": "str", "args": ["str"], "command": ["str"],
             "env": [{"!name": "str", "value": "str", "valueFrom": "object"}],
             "resources": {"requests": "map", "limits": "map"},
             "ports": ["object"], "readinessProbe": "object", "livenessProbe": "object",
             "securityContext": "object", "imagePullPolicy": ("enum", "Always", "IfNotPresent", "Never")}
POD_TEMPLATE = {"metadata": OBJECT_META,
                "spec": {"!containers": [CONTAINER], "terminationGracePeriodSeconds": "int",
                         "serviceAccountName": "str", "nodeSelector": "map", "tolerations": ["object"],
                         "affinity": "object", "securityContext": "object"}}
COUNTERS = "object"  # counters/lists: beta in 1.38, not used here
GAMESERVER_SPEC = {
    "container": "str",
    "ports": [{"!name": "str", "portPolicy": ("enum", "Dynamic", "Static", "Passthrough", "None"),
               "container": "str", "containerPort": "int", "hostPort": "int",
               "protocol": ("enum", "UDP", "TCP", "TCPUDP"), "range": "str"}],
    "health": {"disabled": "bool", "periodSeconds": "int", "failureThreshold": "int",
               "initialDelaySeconds": "int"},
    "scheduling": ("enum", "Packed", "Distributed"),
    "sdkServer": {"logLevel": ("enum", "Info", "Debug", "Error", "Trace"), "grpcPort": "int",
                  "httpPort": "int"},
    "players": {"initialCapacity": "int"},
    "counters": COUNTERS, "lists": COUNTERS,
    "eviction": {"safe": ("enum", "Always", "OnUpgrade", "Never")},
    "!template": POD_TEMPLATE,
}
FLEET = {
    "!apiVersion": ("enum", "agones.dev/v1"), "!kind": ("enum", "Fleet"), "!metadata": OBJECT_META,
    "!spec": {"replicas": "int", "allocationOverflow": "object",
              "scheduling": ("enum", "Packed", "Distributed"),
              "strategy": {"type": ("enum", "RollingUpdate", "Recreate"),
                           "rollingUpdate": {"maxSurge": "intorstr", "maxUnavailable": "intorstr"}},
              "priorities": ["object"],
              "!template": {"metadata": OBJECT_META, "!spec": GAMESERVER_SPEC}},
}
FLEET_AUTOSCALER = {
    "!apiVersion": ("enum", "autoscaling.agones.dev/v1"), "!kind": ("enum", "FleetAutoscaler"),
    "!metadata": OBJECT_META,
    "!spec": {"!fleetName": "str",
              "!policy": {"!type": ("enum", "Buffer", "Webhook", "Counter", "List"),
                          "buffer": {"!bufferSize": "intorstr", "minReplicas": "int",
                                     "maxReplicas": "int"},
                          "webhook": "object", "counter": "object", "list": "object"},
              "sync": {"type": ("enum", "FixedInterval"), "fixedInterval": {"!seconds": "int"}}},
}
SELECTOR = {"matchLabels": "map", "matchExpressions": ["object"],
            "gameServerState": ("enum", "Ready", "Allocated"),
            "players": {"minAvailable": "int", "maxAvailable": "int"},
            "counters": COUNTERS, "lists": COUNTERS}
ALLOCATION = {
    "!apiVersion": ("enum", "allocation.agones.dev/v1"), "!kind": ("enum", "GameServerAllocation"),
    "!metadata": OBJECT_META,
    "!spec": {"selectors": [SELECTOR], "required": SELECTOR, "preferred": [SELECTOR],
              "scheduling": ("enum", "Packed", "Distributed"), "priorities": ["object"],
              "metadata": {"labels": "map", "annotations": "map"},
              "counters": COUNTERS, "lists": COUNTERS, "multiClusterSetting": "object"},
}
KINDS = {"Fleet": FLEET, "FleetAutoscaler": FLEET_AUTOSCALER, "GameServerAllocation": ALLOCATION}


def check(value, schema, path, problems):
    if isinstance(schema, str):
        if not SCALARS[schema](value):
            problems.append(f"{path}: expected {schema}, got {type(value).__name__}")
    elif isinstance(schema, tuple):
        if value not in schema[1:]:
            problems.append(f"{path}: {value!r} is not one of {', '.join(schema[1:])}")
    elif isinstance(schema, list):
        if not isinstance(value, list):
            problems.append(f"{path}: expected a list")
            return
        for i, item in enumerate(value):
            check(item, schema[0], f"{path}[{i}]", problems)
    else:
        if not isinstance(value, dict):
            problems.append(f"{path}: expected a mapping")
            return
        fields = {k.lstrip("!"): v for k, v in schema.items()}
        for k in schema:
            if k.startswith("!") and k[1:] not in value:
                problems.append(f"{path}.{k[1:]}: required")
        for k, v in value.items():
            if k not in fields:
                problems.append(f"{path}.{k}: not a field of Agones {AGONES_VERSION}")
            else:
                check(v, fields[k], f"{path}.{k}", problems)


def exposed_port(dockerfile):
    with open(dockerfile) as f:
        m = re.search(r"^EXPOSE\s+(\d+)", f.read(), re.M)
    return int(m.group(1)) if m else None


def semantic(docs, dockerfile, problems):
    fleets = {d["metadata"]["name"]: (f, d) for f, d in docs if d.get("kind") == "Fleet"}
    for f, fleet in fleets.values():
        gs = fleet["spec"]["template"]["spec"]
        where = f"{f}: spec.template.spec"
        containers = {c["name"]: c for c in gs["template"]["spec"]["containers"]}
        name = gs.get("container", next(iter(containers), ""))
        if name not in containers:
            problems.append(f"{where}.container: no container named '{name}'")
            continue
        c = containers[name]
        port = exposed_port(dockerfile)
        ports = [p.get("containerPort") for p in gs.get("ports", [])]
        if port not in ports:
            problems.append(f"{where}.ports: none is the image's EXPOSE {port}")
        args = c.get("args", [])
        if "--port" in args and int(args[args.index("--port") + 1]) != port:
            problems.append(f"{where}.template...args: --port is not {port}")
        env = {e["name"]: e.get("value") for e in c.get("env", [])}
        if env.get("FEINT_PORT", str(port)) != str(port):
            problems.append(f"{where}...env FEINT_PORT: not {port} (the HEALTHCHECK reads it)")
        ping_s = float(env.get("FEINT_AGONES_HEALTH_PERIOD_S", "2"))
        health = gs.get("health", {})
        if health.get("disabled"):
            problems.append(f"{where}.health.disabled: the server pings; keep the check on")
        if ping_s >= health.get("periodSeconds", 5):
            problems.append(f"{where}.health.periodSeconds: not longer than the server's "
                            f"{ping_s} s ping")
        req = c.get("resources", {}).get("requests", {})
        if "cpu" not in req or "memory" not in req:
            problems.append(f"{where}...resources.requests: cpu and memory are needed")
    for f, d in docs:
        if d.get("kind") == "FleetAutoscaler":
            if d["spec"]["fleetName"] not in fleets:
                problems.append(f"{f}: spec.fleetName: no Fleet '{d['spec']['fleetName']}' here")
            b = d["spec"]["policy"].get("buffer")
            if d["spec"]["policy"]["type"] == "Buffer" and b is None:
                problems.append(f"{f}: spec.policy.buffer: required by type Buffer")
            elif b and b.get("minReplicas", 0) > b.get("maxReplicas", 0):
                problems.append(f"{f}: spec.policy.buffer: minReplicas > maxReplicas")
        if d.get("kind") == "GameServerAllocation":
            for i, s in enumerate(d["spec"].get("selectors", [])):
                fleet = s.get("matchLabels", {}).get("agones.dev/fleet")
                if fleet not in fleets:
                    problems.append(f"{f}: spec.selectors[{i}].matchLabels: agones.dev/fleet "
                                    f"'{fleet}' is not a Fleet here")
                    continue
                labels = fleets[fleet][1]["spec"]["template"].get("metadata", {}).get("labels", {})
                for k, v in s["matchLabels"].items():
                    if k != "agones.dev/fleet" and labels.get(k) != v:
                        problems.append(f"{f}: spec.selectors[{i}].matchLabels.{k}: the fleet's "
                                        f"game servers are not labelled {v!r}")


def main():
    here = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    dockerfile = os.path.join(here, "..", "Dockerfile")
    problems, docs = [], []
    files = sorted(f for f in os.listdir(here) if f.endswith(".yaml"))
    if not files:
        problems.append(f"{here}: no manifests")
    for name in files:
        with open(os.path.join(here, name)) as fh:
            try:
                loaded = [d for d in yaml.safe_load_all(fh) if d is not None]
            except yaml.YAMLError as e:
                problems.append(f"{name}: not YAML: {e}")
                continue
        for d in loaded:
            kind = d.get("kind") if isinstance(d, dict) else None
            if kind not in KINDS:
                problems.append(f"{name}: kind {kind!r} is not one of {', '.join(KINDS)}")
                continue
            check(d, KINDS[kind], f"{name}: {kind}", problems)
            docs.append((name, d))
    if not problems:
        semantic(docs, dockerfile, problems)
    for p in problems:
        print(p)
    kinds = sorted({d["kind"] for _, d in docs})
    if {"Fleet", "FleetAutoscaler", "GameServerAllocation"} - set(kinds):
        print(f"{here}: expected a Fleet, a FleetAutoscaler and a GameServerAllocation")
        problems.append("kinds")
    print(f"check-manifests: {len(docs)} manifest(s), Agones {AGONES_VERSION}: "
          f"{'ok' if not problems else str(len(problems)) + ' problem(s)'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
