#!/usr/bin/env bash
# Builds the feint-server image with rootful podman and tests it for real: a Debian 12 base made
# with debootstrap (no registry), the multi-stage docker/Dockerfile built with --network=host,
# the container run with --network=host on a free port; then /healthz answers, the page loads,
# a WebSocket client joins a room, and `podman stop` ends the server with exit code 0.
# Everything it makes (containers, images, storage) lives in one temporary folder and is removed
# at the end. Needs root. Usage: bash docker/test-image.sh
set -euo pipefail
cd "$(dirname "$0")/.."
started=$(date +%s)
say() { echo "test-image: $*" >&2; }

if [ "$(id -u)" -ne 0 ]; then
  say "needs root (rootful podman)"
  exit 1
fi

# ---- tools, installed only when missing ----------------------------------------------------
packages=(podman buildah debootstrap runc curl python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ---- the Debian mirror, read from this machine's apt sources --------------------------------
mirror=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  mirror=$(awk '/^$/ {u=""} /^URIs:/ {u=$2}
                /^Suites:/ {for (i = 2; i <= NF; i++) if ($i == "bookworm" && u != "") {print u; exit}}' "$f")
  [ -n "$mirror" ] && break
done
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  mirror=$(awk '$1 == "deb" { for (i = 2; i <= NF; i++) if ($i !~ /^\[/) { u = $i; break }
                              if ($(i + 1) == "bookworm") { print u; exit } }' /etc/apt/sources.list)
fi
if [ -z "$mirror" ]; then
  say "no bookworm mirror in /etc/apt/sources.list or /etc/apt/sources.list.d/*.sources"
  exit 1
fi

# ---- podman's configuration, in a folder of its own -----------------------------------------
work=$(mktemp -d "${TMPDIR:-/var/tmp}/feint-image.XXXXXX")
mkdir -p "$work/tmp"
nofile=$(ulimit -Hn)
nproc=$(ulimit -Hu)
if [ "$nproc" = unlimited ] || [ "$nproc" -gt 32768 ]; then nproc=32768; fi
if [ "$nofile" = unlimited ]; then nofile=1048576; fi
fill() { sed -e "s|@WORK@|$work|g" -e "s|@NOFILE@|$nofile|g" -e "s|@NPROC@|$nproc|g" "$1" >"$2"; }
fill docker/containers.conf.in "$work/containers.conf"
fill docker/storage.conf.in "$work/storage.conf"
printf 'unqualified-search-registries = []\n' >"$work/registries.conf"
export CONTAINERS_CONF="$work/containers.conf"
export CONTAINERS_STORAGE_CONF="$work/storage.conf"
export CONTAINERS_REGISTRIES_CONF="$work/registries.conf"
export TMPDIR="$work/tmp"

tag="localhost/feint-server:test-$$"
base="localhost/feint-base:bookworm-$$"
name="feint-image-test-$$"
cleanup() {
  set +e
  podman rm -f -t 0 "$name" >/dev/null 2>&1
  podman rmi -f "$tag" "$base" >/dev/null 2>&1

  umount -R "$work/storage/overlay" 2>/dev/null
  rm -rf "$work"
  say "took $(($(date +%s) - started)) s"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# ---- the base image, without a registry -----------------------------------------------------
say "debootstrap bookworm (minbase) from $mirror"
debootstrap --variant=minbase bookworm "$work/rootfs" "$mirror" >"$work/debootstrap.log" 2>&1 ||
  { tail -20 "$work/debootstrap.log" >&2; exit 1; }
tar -C "$work/rootfs" -c . | podman import -q - "$base" >/dev/null
rm -rf "$work/rootfs"

# ---- build ----------------------------------------------------------------------------------
# --format docker: the OCI image format has no HEALTHCHECK.
say "building the image"
if ! podman build --format docker --network=host --build-arg "BASE=$base" -f docker/Dockerfile -t "$tag" . \
  >"$work/build.log" 2>&1; then
  tail -40 "$work/build.log" >&2
  exit 1
fi
size=$(podman image inspect --format '{{.Size}}' "$tag")
say "image $tag: $((size / 1024 / 1024)) MiB"

# ---- run ------------------------------------------------------------------------------------
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
podman run -d --name "$name" --network=host -e "FEINT_PORT=$port" "$tag" --port "$port" >/dev/null
user=$(podman exec "$name" id -un)
[ "$user" = feint ] || { say "runs as $user, not feint"; exit 1; }

healthy=""
for _ in $(seq 1 120); do  # the server loads its data first: up to 60 s
  if curl -fsS "http://127.0.0.1:$port/healthz" >/dev/null 2>&1; then healthy=1; break; fi
  if [ "$(podman inspect --format '{{.State.Running}}' "$name")" != true ]; then break; fi
  sleep 0.5
done
if [ -z "$healthy" ]; then
  say "/healthz did not answer"; podman logs "$name" >&2 || true; exit 1
fi
say "/healthz answers"
podman healthcheck run "$name" >/dev/null || { say "the image's HEALTHCHECK fails"; exit 1; }
say "HEALTHCHECK passes"

curl -fsS "http://127.0.0.1:$port/" | grep -qi '<html' || { say "GET / is not the page"; exit 1; }
curl -fsS -o /dev/null "http://127.0.0.1:$port/node_modules/three/build/three.module.js" ||
  { say "the page's three.js is not served"; exit 1; }
say "the page loads"

python3 docker/ws-check.py "$port" arena_crowd >&2
if [ -x build/bin/feint-bot ]; then
  build/bin/feint-bot watch --url "ws://127.0.0.1:$port/ws" --room arena_crowd --duration 3 \
    --out "$work/bot.json" >&2
  say "feint-bot watch passes"
fi

podman stop -t 10 "$name" >/dev/null
code=$(podman inspect --format '{{.State.ExitCode}}' "$name")
[ "$code" = 0 ] || { say "exit code after podman stop: $code"; podman logs "$name" >&2; exit 1; }
say "podman stop: exit 0"
say "passed"
