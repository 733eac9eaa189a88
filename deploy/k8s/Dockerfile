# bipedevo image: build stage on Debian 12 with the project's own installer, slim runtime stage.
#   podman build --pull=never -f deploy/k8s/Dockerfile -t bipedevo:0.1.0 .   (or docker build)
# Built with the same build type as tools/build.sh, so that the image's evaluations equal a local
# build's bit for bit (tests/cluster/container_test.sh checks it).
FROM debian:bookworm AS build
# Behind a TLS-intercepting proxy, npm needs its CA: mount it for the build and name it, e.g.
#   podman build -v /etc/ssl/certs/ca-certificates.crt:/run/host-ca.crt:ro \
#     --build-arg NODE_EXTRA_CA_CERTS=/run/host-ca.crt ...
ARG NODE_EXTRA_CA_CERTS
WORKDIR /src
# Dependencies first, each its own layer: a change to the sources rebuilds only the last one.
COPY tools/install-deps.sh tools/setup_steps.sh tools/
RUN bash tools/install-deps.sh --image
COPY package.json package-lock.json ./
RUN npm ci --no-audit --no-fund --loglevel=error
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBIPEDEVO_BUILD_TESTS=OFF -DBIPEDEVO_BUILD_BENCH=OFF \
 && cmake --build /build -j"$(nproc)" --target bipedevo-master bipedevo-worker bipedevo-worker-serve bipedevo-status \
 && mkdir /out && cp /build/master/bipedevo-master /build/worker/bipedevo-worker /build/worker/bipedevo-worker-serve \
      /build/tools/bipedevo-status /out/ && strip /out/*

FROM debian:bookworm-slim
RUN apt-get update \
 && apt-get install -y --no-install-recommends libode8 libzmq5 libprotobuf32 libspdlog1.10 libfmt9 \
      liburdfdom-model3.0 liburdfdom-world3.0 liburdfdom-sensor3.0 liburdfdom-model-state3.0 libconsole-bridge1.0 libtinyxml2.6.2v5 \
      libprometheus-cpp-core1.0 libprometheus-cpp-pull1.0 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 bipedevo
COPY --from=build /out/ /usr/local/bin/
USER 10001
ENTRYPOINT ["/usr/local/bin/bipedevo-worker"]
