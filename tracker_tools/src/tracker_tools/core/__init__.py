"""ROS-free cores of tracker_tools: simulated leg-training recordings and the tracker evaluation on social_sim."""
