# rovercosim distributed run without multicast: Fast DDS nodes are clients of a Fast DDS
# discovery server (`fastdds discovery` from fastdds-tools, in the same image); Cyclone DDS nodes
# use unicast peers (docker/cyclonedds-peers.xml). Same roles, commands and addresses as
# compose.yaml; only the discovery configuration differs. Multicast is disabled on the network
# (Cyclone: AllowMulticast=false; Fast DDS: CLIENT discovery), matching the test bed variant.
#   docker compose -f docker/compose.discovery.yaml up --build --abort-on-container-exit --exit-code-from coordinator
# A mixed-vendor run needs both: Fast DDS processes find each other through the server, Cyclone
# processes through their peers list, and Fast DDS <-> Cyclone discovery is SPDP unicast, which
# the server does not relay; use compose.yaml (multicast) for mixed vendors.
name: rovercosim-discovery

# One image for all services (built once, the other builds hit the layer cache).
x-node: &node
  image: rovercosim:latest
  build: &build
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    ROVERCOSIM_DDS_LOOPBACK: "0"
    FASTRTPS_DEFAULT_PROFILES_FILE: /opt/rovercosim/docker/fastdds-discovery-client.xml
    CYCLONEDDS_URI: file:///opt/rovercosim/docker/cyclonedds-peers.xml
  volumes:
    - ${ROVERCOSIM_OUT:-./out}:/data
  init: true
  stop_grace_period: 5s
  depends_on: [discovery]

services:
  discovery:
    image: rovercosim:latest
    build: *build
    hostname: discovery
    init: true
    networks:
      rovercosim: { ipv4_address: 172.28.0.2 }
    command: ["fastdds", "discovery", "-i", "0", "-l", "172.28.0.2", "-p", "11811"]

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
    networks:
      rovercosim: { ipv4_address: 172.28.0.11 }
    command: ["rovercosim", "node", "--role", "plant", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  terrain:
    <<: *node
    hostname: terrain
    networks:
      rovercosim: { ipv4_address: 172.28.0.12 }
    command: ["rovercosim", "node", "--role", "terrain", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  controller:
    <<: *node
    hostname: controller
    networks:
      rovercosim: { ipv4_address: 172.28.0.13 }
    command: ["rovercosim", "node", "--role", "controller", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  logger:
    <<: *node
    hostname: logger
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
