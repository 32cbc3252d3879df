<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS 0.10 configuration for runs without multicast: unicast discovery to the hosts
     of the five roles, by name (compose.discovery.yaml: the compose network's DNS resolves the
     service names; the namespace test bed writes them into each namespace's hosts file). Used
     through CYCLONEDDS_URI=file:///opt/rovercosim/docker/cyclonedds-peers.xml with
     ROVERCOSIM_DDS_LOOPBACK=0. Cyclone resolves the names when a node starts and drops (with a
     warning, "unknown address") a peer whose container is not up yet; that pair still meets,
     because the later node resolves the earlier one and its SPDP is answered. On hosts of your
     own, put their names or addresses here. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <!-- Repair timing for lock-step runs under packet loss: see cyclonedds-udp.xml. -->
    <Internal>
      <NackDelay>1ms</NackDelay>
      <HeartbeatInterval min="1ms" minsched="2ms" max="100ms">10ms</HeartbeatInterval>
      <AutoReschedNackDelay>50ms</AutoReschedNackDelay>
    </Internal>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="coordinator"/>
        <Peer Address="plant"/>
        <Peer Address="terrain"/>
        <Peer Address="controller"/>
        <Peer Address="logger"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
