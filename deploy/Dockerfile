# Image for deploy/k8s: the release binary with config/ and deploy/soils/ in the repository's
# layout (the grids name their soil files relative to it). Build from the repository root:
#   docker build -f deploy/Dockerfile -t wheel-reconfig:latest .
FROM rust:1.88-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked --bin wheel-reconfig

FROM debian:bookworm-slim
COPY --from=build /src/target/release/wheel-reconfig /usr/local/bin/wheel-reconfig
WORKDIR /opt/wheel-reconfig
COPY config ./config
COPY deploy/soils ./deploy/soils
