# rovercosim distributed run without multicast: Fast DDS nodes are clients of a Fast DDS
# discovery server (`fastdds discovery` from fastdds-tools, in the same image); Cyclone DDS nodes
# use unicast peers (docker/cyclonedds-peers.xml). Same roles, commands and variables as
# compose.yaml; only the discovery configuration differs. No multicast (Cyclone:
# AllowMulticast=false; Fast DDS: CLIENT discovery), matching the test bed variant. The
# configuration files name the server and the peers by service name (discovery, coordinator,
# plant, terrain, controller, logger), which the compose network's DNS resolves.
#   docker compose -f docker/compose.discovery.yaml up --build --abort-on-container-exit --exit-code-from coordinator
#   podman-compose -f docker/compose.discovery.yaml up --abort-on-container-exit --exit-code-from coordinator
# A mixed-vendor run needs both: Fast DDS processes find each other through the server, Cyclone
# processes through their peers list, and Fast DDS <-> Cyclone discovery is SPDP unicast, which
# the server does not relay; use compose.yaml (multicast) for mixed vendors.
name: rovercosim-discovery

# One image for all services (built once, the other builds hit the layer cache).
x-node: &node
  image: ${ROVERCOSIM_IMAGE:-rovercosim:latest}
  build: &build
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    ROVERCOSIM_DDS_LOOPBACK: "0"
    FASTRTPS_DEFAULT_PROFILES_FILE: /opt/rovercosim/docker/fastdds-discovery-client.xml
    CYCLONEDDS_URI: file:///opt/rovercosim/docker/cyclonedds-peers.xml
  volumes:
    - ${ROVERCOSIM_OUT:-./out}:/data
  # Who owns what lands in ROVERCOSIM_OUT: e.g. ROVERCOSIM_USER=$(id -u):$(id -g) (create the
  # folder first, or Docker makes it as root). Default root, as the image.
  user: "${ROVERCOSIM_USER:-0:0}"
  init: true
  stop_grace_period: 5s
  depends_on: [discovery]

services:
  discovery:
    image: ${ROVERCOSIM_IMAGE:-rovercosim:latest}
    build: *build
    hostname: discovery
    init: true
    command: ["fastdds", "discovery", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]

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
    command: ["rovercosim", "node", "--role", "plant", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  terrain:
    <<: *node
    hostname: terrain
    command: ["rovercosim", "node", "--role", "terrain", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  controller:
    <<: *node
    hostname: controller
    command: ["rovercosim", "node", "--role", "controller", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}"]

  logger:
    <<: *node
    hostname: logger
    command: ["rovercosim", "node", "--role", "logger", "--domain", "${ROVERCOSIM_DOMAIN:-17}",
              "--dds", "${ROVERCOSIM_DDS:-fastdds}", "--out", "/data/run"]
