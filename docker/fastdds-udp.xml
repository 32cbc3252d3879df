<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 default participant profile for multi-host runs with multicast discovery
     (compose.yaml, namespace test bed): UDPv4 only, no shared-memory transport, because
     containers / hosts do not share /dev/shm and SHM would be chosen for peers that look local.
     Used through FASTRTPS_DEFAULT_PROFILES_FILE with ROVERCOSIM_DDS_LOOPBACK=0. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>rovercosim_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="rovercosim_udp" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>rovercosim_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
