"""intervade on ROS 1 (docs/ros.md): `frames` (intervade's commands and ROS twists, exact
rigid-body motion; no rospy), and the rospy parts the nodes in ../../scripts use."""
