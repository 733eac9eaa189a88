# bipedevo image: build stage on Debian 12 with the project's own installer, slim runtime stage.
#   docker build -f deploy/k8s/Dockerfile -t bipedevo:0.1.0 .
FROM debian:bookworm AS build
WORKDIR /src
COPY . .
RUN bash tools/install-deps.sh \
 && cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DBIPEDEVO_BUILD_TESTS=OFF -DBIPEDEVO_BUILD_BENCH=OFF \
 && cmake --build /build -j"$(nproc)" --target bipedevo-master bipedevo-worker bipedevo-worker-serve bipedevo-status

FROM debian:bookworm-slim
RUN apt-get update \
 && apt-get install -y --no-install-recommends libode8 libzmq5 libprotobuf32 libspdlog1.10 libfmt9 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 bipedevo
COPY --from=build /build/master/bipedevo-master /build/worker/bipedevo-worker /build/worker/bipedevo-worker-serve /build/tools/bipedevo-status /usr/local/bin/
USER 10001
ENTRYPOINT ["/usr/local/bin/bipedevo-worker"]
