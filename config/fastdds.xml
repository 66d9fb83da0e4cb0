<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS transports for the throw-basket nodes (env.sh points FASTRTPS_DEFAULT_PROFILES_FILE here).
  Fast DDS's built-in shared-memory transport has 0.5 MB segments, so a 640x480 colour (0.9 MB) or
  depth (1.2 MB) frame goes over UDP loopback in fragments, and best-effort (sensor-data QoS) drops a
  whole frame when one fragment is lost: python -m throw_sim.bench_camera lost 60% of the frames
  (12 of 30 per sim second, idle machine). With 16 MB shared-memory segments the frames go whole
  through shared memory: 0% lost. UDP stays for discovery and for anything the segment cannot take.
  A new participant announces itself 30 times at 50 ms (Fast DDS: 5 in 0.5 s), so that a process
  started next to running ones finds them at once (the `ros2` stand-in's own profile,
  src/throw_cli/throw_cli/fastdds_cli.xml, does the same when no profile file is named).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>shm_frames</transport_id>
      <type>SHM</type>
      <segment_size>16777216</segment_size>
      <maxMessageSize>4194304</maxMessageSize>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>udp_loopback</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="throw_basket_participant" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>shm_frames</transport_id>
        <transport_id>udp_loopback</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
      <builtin>
        <discovery_config>
          <initialAnnouncements>
            <count>30</count>
            <period><sec>0</sec><nanosec>50000000</nanosec></period>
          </initialAnnouncements>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
