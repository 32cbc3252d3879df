# rovercosim distributed run, one service per role on one bridge network (multicast discovery).
#   docker compose -f docker/compose.yaml up --build --abort-on-container-exit --exit-code-from coordinator
# Variables (shell or .env): ROVERCOSIM_DOMAIN (DDS domain id of the run, 0..232, default 17),
# ROVERCOSIM_DDS (fastdds | cyclonedds for every node; or set one service's --dds by hand for
# a mixed-vendor run), ROVERCOSIM_SCENARIO (path inside the image), ROVERCOSIM_OUT (host folder
# for the recording and result). Every service runs exactly the command the namespace test bed
# runs in its namespace for that role, with the same environment (docs/deployment.md).
# Fixed addresses (address plan 172.28.0.0/24) so the no-multicast variant's configuration files
# (compose.discovery.yaml) are valid here and in the test bed alike.
name: rovercosim

# One image for all services (built once, the other builds hit the layer cache).
x-node: &node
  image: rovercosim:latest
  build: &build
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    ROVERCOSIM_DDS_LOOPBACK: "0"
    FASTRTPS_DEFAULT_PROFILES_FILE: /opt/rovercosim/docker/fastdds-udp.xml
    CYCLONEDDS_URI: file:///opt/rovercosim/docker/cyclonedds-udp.xml
  volumes:
    - ${ROVERCOSIM_OUT:-./out}:/data
  init: true
  stop_grace_period: 5s

services:
  coordinator:
    <<: *node
    hostname: coordinator
    networks:
      rovercosim: { ipv4_address: 172.28.0.10 }
    command: ["rovercosim", "node", "--role", "coordinator", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}",
              "--scenario", "${ROVERCOSIM_SCENARIO:-/opt/rovercosim/scenarios/flat-settle.json}",
              "--out", "/data/coordinator"]

  plant:
    <<: *node
    hostname: plant
    depends_on: [coordinator]
    networks:
      rovercosim: { ipv4_address: 172.28.0.11 }
    command: ["rovercosim", "node", "--role", "plant", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  terrain:
    <<: *node
    hostname: terrain
    depends_on: [coordinator]
    networks:
      rovercosim: { ipv4_address: 172.28.0.12 }
    command: ["rovercosim", "node", "--role", "terrain", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  controller:
    <<: *node
    hostname: controller
    depends_on: [coordinator]
    networks:
      rovercosim: { ipv4_address: 172.28.0.13 }
    command: ["rovercosim", "node", "--role", "controller", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  logger:
    <<: *node
    hostname: logger
    depends_on: [coordinator]
    networks:
      rovercosim: { ipv4_address: 172.28.0.14 }
    command: ["rovercosim", "node", "--role", "logger", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}", "--out", "/data/run"]

networks:
  rovercosim:
    driver: bridge
    ipam:
      config:
        - subnet: 172.28.0.0/24
