# One image for every role of a distributed rovercosim run (coordinator, plant, terrain,
# controller, logger) and for the Fast DDS discovery server (fastdds-tools is in setup.sh).
# Build from the project root:  docker build -f docker/Dockerfile -t rovercosim .
#                          or:  podman build -f docker/Dockerfile -t rovercosim .
# The project's own scripts/setup.sh installs the Debian packages and builds, as on a developer
# machine, with --no-tests: only what runs (rovercosim, the example nodes), not the test suite,
# benchmarks and fuzzers, nor the packages only they need. tests/containers builds this image and
# runs the compose files with it (ctest -L containers, docs/deployment.md).
FROM debian:12

# setup.sh runs apt-get itself (as root here, so no sudo).
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /opt/rovercosim
COPY . /opt/rovercosim
# JOBS bounds the parallel build (memory). CCACHE_DIR: a compiler cache mounted into the build,
# e.g. the host's own, which setup.sh fills with paths relative to the project (podman only:
# Docker has no volumes at build time), what tests/containers does:
#   podman build -v "$(ccache -k cache_dir)":/ccache --build-arg CCACHE_DIR=/ccache -f docker/Dockerfile -t rovercosim .
# Unset, no cache is used and none goes into the image.
ARG JOBS=2
ARG CCACHE_DIR=
RUN if [ -z "$CCACHE_DIR" ]; then unset CCACHE_DIR; export CCACHE_DISABLE=1; fi \
 && BUILD_DIR=/opt/rovercosim/build JOBS=${JOBS} scripts/setup.sh --no-tests \
 && ln -s /opt/rovercosim/build/services/rovercosim /usr/local/bin/rovercosim \
 && rm -rf /var/lib/apt/lists/* \
 && rovercosim --help >/dev/null

# Multi-host defaults: DDS on the container's network interface (not loopback only), Fast DDS
# over UDPv4 only (containers do not share /dev/shm, so its shared-memory transport cannot
# carry data between them). compose.yaml sets the same variables explicitly.
ENV ROVERCOSIM_DDS_LOOPBACK=0 \
    FASTRTPS_DEFAULT_PROFILES_FILE=/opt/rovercosim/docker/fastdds-udp.xml

VOLUME /data
CMD ["rovercosim", "--help"]
