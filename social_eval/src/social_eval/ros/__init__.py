"""ROS glue: episode recorder, personal-space markers, calibration TF."""
