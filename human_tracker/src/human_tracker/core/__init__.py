"""ROS-free algorithms of human_tracker. Nothing in this package imports rospy or ROS messages."""
