<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 configuration: 127.0.0.1 only, multicast off, unicast discovery through the
     loopback peer (research dds-feasibility §0). The runtime passes the same XML to
     dds_create_domain() (components/runtime/src/cyclone_config.cpp); this file is for external
     Cyclone programs and tools:  CYCLONEDDS_URI=file://$PWD/bringup/dds/cyclonedds_loopback.xml <program>
     Note: Cyclone 0.10 binds its two unicast receive sockets to 0.0.0.0 (no option to change it) but
     advertises and sends only on 127.0.0.1. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
