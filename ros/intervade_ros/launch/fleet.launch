<!-- A fleet of intervade_ros robots: the world node (the bodies; the fleet stops when it
     does) and `robots` robot nodes, each swap and run given as the JSON of
     intervade.node.Swap and FleetRun (the `robots` of the swap must match). With bag:=FILE,
     rosbag records every topic. Run with ROS_PACKAGE_PATH holding this package's folder
     (docs/ros.md):

       roslaunch intervade_ros fleet.launch robots:=6 swap:='{"robots": 6, "sphere_radius": 2.5}' out:=/tmp/fleet
-->
<launch>
  <arg name="robots" default="6"/>
  <arg name="swap" default="{&quot;robots&quot;: 6, &quot;sphere_radius&quot;: 2.5}"/>
  <arg name="run" default="{&quot;clock_offset&quot;: 0.02}"/>
  <arg name="out"/>
  <arg name="bag" default=""/>
  <arg name="time_limit" default="60"/>
  <!-- The interpreter of the nodes: one with rospy and intervade importable. -->
  <arg name="python" default="/usr/bin/python3"/>
  <arg name="markers" default="true"/>
  <!-- Bound (s) on the delay from a robot's decision to its twist reaching the body. -->
  <arg name="actuation_delay" default="0.05"/>
  <!-- The world stands for physics, which does not wait for the robots' processors: on one
       machine it runs at a higher priority (niceness below 0: root only; otherwise `nice`
       warns and it runs at the default), so that a loaded CPU delays the robots' decisions
       (which the protocol covers: their messages age) and not the bodies' motion. With the
       fleet at real-time priority (scripts/ros-fleet.py), `chrt -r 2` puts it above them. -->
  <arg name="world_prefix" default="nice -n -10"/>
  <node pkg="intervade_ros" type="world_node" name="world" required="true" output="log" launch-prefix="$(arg world_prefix) $(arg python)">
    <param name="swap" type="str" value="$(arg swap)"/>
    <param name="out" value="$(arg out)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
  </node>
  <include file="$(dirname)/robots.launch">
    <arg name="robots" value="$(arg robots)"/>
    <arg name="swap" value="$(arg swap)"/>
    <arg name="run" value="$(arg run)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="python" value="$(arg python)"/>
    <arg name="markers" value="$(arg markers)"/>
    <arg name="actuation_delay" value="$(arg actuation_delay)"/>
  </include>
  <node if="$(eval arg('bag') != '')" pkg="rosbag" type="record" name="record" args="-a -O $(arg bag)"/>
</launch>
