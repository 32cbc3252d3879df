<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS 0.10 configuration for multi-host runs with multicast discovery (compose.yaml,
     namespace test bed), through CYCLONEDDS_URI with ROVERCOSIM_DDS_LOOPBACK=0. Only the repair
     timing differs from Cyclone's defaults. A run is lock-step, so a lost datagram stalls every
     node until it is repaired; with the defaults a reader waits NackDelay = 100 ms before it asks
     for a sample a heartbeat announced missing, so 5 % silent loss made a 1500-step run take
     ~60 s (40 ms per step) and 20 % aborted it on a 1 s status gap (coordinator heartbeat
     timeout). cyclonedds-peers.xml carries the same <Internal> settings. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Internal>
      <NackDelay>1ms</NackDelay>
      <HeartbeatInterval min="1ms" minsched="2ms" max="100ms">10ms</HeartbeatInterval>
      <AutoReschedNackDelay>50ms</AutoReschedNackDelay>
    </Internal>
  </Domain>
</CycloneDDS>
