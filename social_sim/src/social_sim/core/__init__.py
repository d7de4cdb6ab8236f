"""ROS-free simulation core (numpy only). Nothing in this package imports rospy or ROS messages."""
