<?xml version="1.0" encoding="UTF-8"?>
<!-- A deployment profile for a real network (NOT used by tests, the demo or CI): UDPv4 on
     the interfaces listed below, discovery by unicast initial peers (list the robots and the
     base station), no multicast. Edit the addresses, then pass this file with the option
     dds-profile. For a fleet, see discovery_server.xml instead. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>skidloc_udp_lan</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>192.168.1.10</address>  <!-- this machine's address on the robot network -->
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="skidloc" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>skidloc_udp_lan</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>2</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <initialPeersList>
            <locator><udpv4><address>192.168.1.20</address></udpv4></locator>  <!-- a peer -->
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
    <data_writer profile_name="skidloc_writer" is_default_profile="true">
      <qos><data_sharing><kind>OFF</kind></data_sharing></qos>
    </data_writer>
    <data_reader profile_name="skidloc_reader" is_default_profile="true">
      <qos><data_sharing><kind>OFF</kind></data_sharing></qos>
    </data_reader>
  </profiles>
</dds>
