"""Thin ROS glue around :mod:`social_sim.core`."""
