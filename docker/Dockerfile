# syntax=docker/dockerfile:1
# feint-server as a container image. Build from the repository root:
#   podman build -f docker/Dockerfile --build-arg BASE=<a Debian 12 image> -t feint-server .
# The base image is an argument because images are made locally (see docker/test-image.sh).
ARG BASE=debian:bookworm-slim

# ---- build: the project's own setup script and the release preset, nothing else ----------
FROM ${BASE} AS build
# Compile jobs (the machines we build on have two cores and are shared).
ARG JOBS=2
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
COPY . .
# .ci/setup installs the toolchain and libraries (it is idempotent and needs no sudo as root);
# FEINT_SETUP_TESTS=0 leaves out the browser and the other test-only tools.
# The web client's npm dependencies come in with the build context, installed on the machine
# that builds by its own .ci/setup (there is no npm in the image); setup is told they match
# web/package-lock.json, which it compares against a copy kept beside them.
RUN if [ -d web/node_modules/three ]; then \
      cp web/package-lock.json web/node_modules/.package-lock.json.src; fi \
 && FEINT_SETUP_TESTS=0 bash .ci/setup \
 && cmake --preset release \
 && cmake --build --preset release --target feint-server --parallel "${JOBS}"

# ---- runtime: the server, its shared libraries, the web client, the protocol codec, the data --
FROM ${BASE}
ENV DEBIAN_FRONTEND=noninteractive
# Only the runtime libraries feint-server links (ldd), and curl for the health check.
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libspdlog1.10 libfmt9 libprometheus-cpp-core1.0 libstdc++6 curl ca-certificates \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/archives/*.deb \
 && useradd --system --uid 10001 --home-dir /srv/feint --shell /usr/sbin/nologin feint
COPY --from=build /src/build/bin/feint-server /usr/local/bin/feint-server
COPY --from=build /src/scenarios /srv/feint/scenarios
COPY --from=build /src/protocol/js /srv/feint/protocol/js
# The page and the two libraries it loads at run time (three, chart.js and its @kurkle/color).
COPY --from=build /src/web/index.html /src/web/style.css /srv/feint/web/
COPY --from=build /src/web/src /srv/feint/web/src
COPY --from=build /src/web/node_modules/three /srv/feint/web/node_modules/three
COPY --from=build /src/web/node_modules/chart.js /srv/feint/web/node_modules/chart.js
COPY --from=build /src/web/node_modules/@kurkle /srv/feint/web/node_modules/@kurkle
USER feint
WORKDIR /srv/feint
# The one port: HTTP (page, /healthz, /readyz, /metrics) and the WebSocket (/ws). When the
# port is changed (CMD --port N), set FEINT_PORT=N too: the health check reads it.
ENV FEINT_PORT=7777
EXPOSE 7777
HEALTHCHECK --interval=10s --timeout=3s --start-period=30s --retries=3 \
  CMD curl -fsS "http://127.0.0.1:${FEINT_PORT}/healthz" || exit 1
STOPSIGNAL SIGTERM
# Exec form: the server is PID 1 and handles SIGTERM itself (asio signal_set): clients get close
# 1001, the summary is written, exit 0. CMD holds the replaceable arguments: give the port
# again when replacing it (e.g. --port 7777 --scenario NAME).
ENTRYPOINT ["/usr/local/bin/feint-server", "--host", "0.0.0.0", \
            "--scenarios-dir", "/srv/feint/scenarios", "--web-dir", "/srv/feint/web", \
            "--protocol-js-dir", "/srv/feint/protocol/js"]
CMD ["--port", "7777"]
