<?xml version="1.0" encoding="UTF-8"?>
<!-- needlesteer's DDS configuration for a ROS 2 network (docs/DAEMON.md "DDS configurations"):
     participants discover each other by multicast on one named network interface, as a ROS 2
     node does by default (rmw_cyclonedds_cpp, rmw_fastrtps_cpp); the samples themselves go by
     unicast. The interface is ${NEEDLESTEER_DDS_INTERFACE}: needlesteerd sets it from
     daemon.dds_interface (whose other interfaces' datagrams it drops); a client of this file
     exports it (NEEDLESTEER_DDS_INTERFACE=eth0 CYCLONEDDS_URI=file://.../ros2.xml). The domain
     is the participant's: needlesteerd takes ROS_DOMAIN_ID with
     daemon.dds_domain_variable = "ROS_DOMAIN_ID". -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${NEEDLESTEER_DDS_INTERFACE}" multicast="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
