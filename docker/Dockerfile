# One image for every role of a distributed rovercosim run (coordinator, plant, terrain,
# controller, logger) and for the Fast DDS discovery server (fastdds-tools is in setup.sh).
# Build from the project root:  docker build -f docker/Dockerfile -t rovercosim .
# The project's own scripts/setup.sh installs the Debian packages and builds, exactly as on a
# developer machine, so the image and the namespace test bed run the same binaries.
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive
# setup.sh runs apt-get itself (as root here, so no sudo); ca-certificates for npm in tests.
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends ca-certificates \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /opt/rovercosim
COPY . /opt/rovercosim
# JOBS bounds the parallel build (memory); the build tree stays in the image for `ctest`.
ARG JOBS=2
RUN BUILD_DIR=/opt/rovercosim/build JOBS=${JOBS} scripts/setup.sh \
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
