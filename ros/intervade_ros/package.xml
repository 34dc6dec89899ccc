<?xml version="1.0"?>
<!-- intervade's robots on ROS 1: a robot node per robot (odometry in, cmd_vel out, neighbours'
     messages on /intervade/messages, its proved free set as markers) and a world node that
     integrates every robot's twist exactly. Found by ROS_PACKAGE_PATH (docs/ros.md); no
     catkin build: the nodes are Python scripts on top of the intervade package. -->
<package format="2">
  <name>intervade_ros</name>
  <version>0.1.0</version>
  <description>Guaranteed collision avoidance for groups of robots by interval analysis, on ROS 1</description>
  <maintainer email="intervade@example.invalid">intervade</maintainer>
  <license>MIT OR Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
</package>
