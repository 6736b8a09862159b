# shellseg-server container image.
#
#   docker build -t shellseg-server .
#   docker run --rm -p 50051:50051 -p 9464:9464 shellseg-server
#
# Stage 1 builds on Debian 12 with the same script as developers and CI
# (scripts/install-deps.sh). Stage 2 is debian:12-slim with only the shared
# libraries the binary links against, found with ldd and mapped to their Debian
# packages with dpkg -S, so the runtime list cannot drift from the build.
FROM debian:12 AS build
COPY scripts/install-deps.sh /src/scripts/install-deps.sh
RUN /src/scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSHELLSEG_BUILD_TESTS=OFF \
 && cmake --build /build --target shellseg-server \
 && install -D -m 0755 -s /build/server/shellseg-server /out/usr/local/bin/shellseg-server
# The Debian packages that own every shared library the server loads. With
# merged /usr, dpkg may know a library under /lib rather than /usr/lib.
RUN set -eu; \
    for lib in $(ldd /out/usr/local/bin/shellseg-server | awk '$2 == "=>" && $3 ~ /^\// {print $3}'); do \
      real=$(readlink -f "$lib"); \
      dpkg -S "$real" 2>/dev/null || dpkg -S "${real#/usr}" 2>/dev/null \
        || { echo "no package owns $lib" >&2; exit 1; }; \
    done | cut -d: -f1 | sort -u > /out/runtime-packages.txt; \
    cat /out/runtime-packages.txt

FROM debian:12-slim AS runtime
COPY --from=build /out/runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive xargs -a /tmp/runtime-packages.txt \
      apt-get install -y -qq --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt \
 && useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin shellseg
COPY --from=build /out/usr/local/bin/shellseg-server /usr/local/bin/shellseg-server

# Stateless: nothing is written to disk, so the root filesystem can be read-only.
USER 10001:10001
ENV SHELLSEG_LISTEN=0.0.0.0:50051 \
    SHELLSEG_METRICS_LISTEN=0.0.0.0:9464
EXPOSE 50051 9464
# SIGTERM drains (health NOT_SERVING, in-flight jobs finish within
# SHELLSEG_DRAIN_GRACE, exit 0); the server is PID 1 and reaps its own workers.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/shellseg-server"]
