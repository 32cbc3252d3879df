<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS 0.10 configuration for runs without multicast: unicast discovery to the fixed
     addresses of the address plan (docs/deployment.md, 172.28.0.0/24). Used through
     CYCLONEDDS_URI=file:///opt/rovercosim/docker/cyclonedds-peers.xml with
     ROVERCOSIM_DDS_LOOPBACK=0 (compose.discovery.yaml, namespace test bed). -->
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
        <Peer Address="172.28.0.10"/>
        <Peer Address="172.28.0.11"/>
        <Peer Address="172.28.0.12"/>
        <Peer Address="172.28.0.13"/>
        <Peer Address="172.28.0.14"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
