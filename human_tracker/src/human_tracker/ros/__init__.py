"""Thin ROS 1 glue of human_tracker: parameters, subscriptions, TF, message conversion, publishing."""
