<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS profile of the ros2 stand-in's own short-lived node (throw_cli.cli_node).
     Fast DDS announces a new participant 5 times in 0.5 s; a participant that missed
     them answers only at its next periodic announcement, so a command that queries
     the graph soon after start-up often saw nothing for 1-3 s on this machine.
     Announcing 30 times at 50 ms keeps asking for 1.5 s. Used only when the
     environment names no Fast DDS profile file of its own. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="throw_cli" is_default_profile="true">
    <rtps>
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
