"""social_sim: the built-in simulated world (legged pedestrians, LiDAR, camera emulation, robot)."""
