<?xml version="1.0" encoding="UTF-8"?>
<!-- needlesteer's default DDS configuration: loopback only, unicast discovery, no multicast.
     Clients on the same machine use it too (CYCLONEDDS_URI=file://.../loopback.xml, or
     needlectl's default). Another machine needs a configuration naming its real interface. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
