<?xml version="1.0" encoding="UTF-8"?>
<!-- The loopback configuration with Cyclone DDS's shared-memory transport (iceoryx): samples
     between processes of this machine go through /dev/shm, discovery still over loopback. The
     iox-roudi daemon must run first (config/dds/roudi.toml, systemd/iox-roudi.service), otherwise
     creating a participant waits for it forever. -->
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
    <SharedMemory>
      <Enable>true</Enable>
      <LogLevel>warn</LogLevel>
    </SharedMemory>
  </Domain>
</CycloneDDS>
