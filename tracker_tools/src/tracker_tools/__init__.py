"""tracker_tools: offline training and evaluation of human_tracker on social_sim (ROS-free cores in ``core``)."""
