<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 default participant profile for runs without multicast: every node is a
     CLIENT of the discovery server started with `fastdds discovery -i 0 -l 0.0.0.0 -p 11811`
     on the host named "discovery" (compose.discovery.yaml, where the compose network's DNS
     resolves the service name; the namespace test bed writes it into each namespace's hosts
     file). Fast DDS resolves the name when the participant starts. Server id 0 has the GUID
     prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41. UDPv4 only, as in fastdds-udp.xml. On hosts of
     your own, put the server's name or address here. -->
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
                      <address>discovery</address>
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
