<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 default participant profile for runs without multicast: every node is a
     CLIENT of the discovery server started with `fastdds discovery -i 0 -l 172.28.0.2 -p 11811`
     (compose.discovery.yaml, namespace test bed). Server id 0 has the GUID prefix
     44.53.00.5f.45.50.52.4f.53.49.4d.41. UDPv4 only, as in fastdds-udp.xml.
     Address plan (docs/deployment.md): 172.28.0.0/24, discovery server 172.28.0.2. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>rovercosim_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="rovercosim_discovery_client" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>rovercosim_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>172.28.0.2</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
