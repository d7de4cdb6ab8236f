"""ROS-free evaluation core: personal-space port, episode data, metrics, report, plots."""
