# rovercosim distributed run, one service per role on the project's default bridge network
# (multicast discovery).
#   docker compose -f docker/compose.yaml up --build --abort-on-container-exit --exit-code-from coordinator
#   podman-compose -f docker/compose.yaml up --abort-on-container-exit --exit-code-from coordinator
# Variables (shell or .env): ROVERCOSIM_DOMAIN (DDS domain id of the run, 0..232, default 17),
# ROVERCOSIM_DDS (fastdds | cyclonedds for every node; or set one service's --dds by hand for
# a mixed-vendor run), ROVERCOSIM_SCENARIO (path inside the container, e.g. /data/NAME.json for
# a scenario of your own in ROVERCOSIM_OUT), ROVERCOSIM_OUT (host folder for the recording and
# result, default docker/out), ROVERCOSIM_USER (uid:gid the nodes run as, default 0:0),
# ROVERCOSIM_IMAGE (default rovercosim:latest). Every service runs
# exactly the command the namespace test bed runs in its namespace for that role, with the same
# environment (docs/deployment.md). No fixed addresses: services find each other by multicast
# here and by service name in compose.discovery.yaml (podman-compose 1.0.3, Debian 12's, does
# not take ipv4_address at all, and a fixed subnet can collide with the host's).
name: rovercosim

# One image for all services (built once, the other builds hit the layer cache).
x-node: &node
  image: ${ROVERCOSIM_IMAGE:-rovercosim:latest}
  build: &build
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    ROVERCOSIM_DDS_LOOPBACK: "0"
    FASTRTPS_DEFAULT_PROFILES_FILE: /opt/rovercosim/docker/fastdds-udp.xml
    CYCLONEDDS_URI: file:///opt/rovercosim/docker/cyclonedds-udp.xml
  volumes:
    - ${ROVERCOSIM_OUT:-./out}:/data
  # Who owns what lands in ROVERCOSIM_OUT: e.g. ROVERCOSIM_USER=$(id -u):$(id -g) (create the
  # folder first, or Docker makes it as root). Default root, as the image.
  user: "${ROVERCOSIM_USER:-0:0}"
  init: true
  stop_grace_period: 5s

services:
  coordinator:
    <<: *node
    hostname: coordinator
    command: ["rovercosim", "node", "--role", "coordinator", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}",
              "--scenario", "${ROVERCOSIM_SCENARIO:-/opt/rovercosim/scenarios/flat-settle.json}",
              "--out", "/data/coordinator"]

  plant:
    <<: *node
    hostname: plant
    depends_on: [coordinator]
    command: ["rovercosim", "node", "--role", "plant", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  terrain:
    <<: *node
    hostname: terrain
    depends_on: [coordinator]
    command: ["rovercosim", "node", "--role", "terrain", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  controller:
    <<: *node
    hostname: controller
    depends_on: [coordinator]
    command: ["rovercosim", "node", "--role", "controller", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  logger:
    <<: *node
    hostname: logger
    depends_on: [coordinator]
    command: ["rovercosim", "node", "--role", "logger", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}", "--out", "/data/run"]
