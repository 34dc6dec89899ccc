<!-- Robots id, id+1, ..., robots-1: one intervade_ros robot node each, in namespace
     robot_<id> (topics odom, cmd_vel, free_set), by recursion (ROS 1 launch files have no
     loop). Included by fleet.launch. -->
<launch>
  <arg name="robots"/>
  <arg name="id" default="0"/>
  <arg name="swap"/>
  <arg name="run"/>
  <arg name="out"/>
  <arg name="python"/>
  <arg name="markers" default="true"/>
  <arg name="actuation_delay"/>
  <group if="$(eval arg('id') &lt; arg('robots'))">
    <node pkg="intervade_ros" type="robot_node" name="robot" ns="robot_$(arg id)" output="log"
          launch-prefix="$(arg python)">
      <param name="id" value="$(arg id)"/>
      <param name="swap" type="str" value="$(arg swap)"/>
      <param name="run" type="str" value="$(arg run)"/>
      <param name="out" value="$(arg out)"/>
      <param name="markers" value="$(arg markers)"/>
      <param name="actuation_delay" value="$(arg actuation_delay)"/>
    </node>
    <include file="$(dirname)/robots.launch">
      <arg name="robots" value="$(arg robots)"/>
      <arg name="id" value="$(eval arg('id') + 1)"/>
      <arg name="swap" value="$(arg swap)"/>
      <arg name="run" value="$(arg run)"/>
      <arg name="out" value="$(arg out)"/>
      <arg name="python" value="$(arg python)"/>
      <arg name="markers" value="$(arg markers)"/>
      <arg name="actuation_delay" value="$(arg actuation_delay)"/>
    </include>
  </group>
</launch>
