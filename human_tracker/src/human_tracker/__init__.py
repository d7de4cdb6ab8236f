"""human_tracker: people detection and tracking (ROS-free cores in ``core``, ROS glue in ``ros``)."""
