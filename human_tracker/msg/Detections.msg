# All detections of one sensor frame (one scan, one image); stamp = measurement time.
# coverage says what an empty (or short) list means:
#   COVERAGE_FULL (0, the default): the sensor could have seen everybody in its view, so nobody else
#     is there (the fusion's camera false-positive check counts a miss for a LiDAR-only track in view);
#   COVERAGE_PARTIAL (1): the frame could not have seen every person in view -- a camera frame without
#     usable depth at a person it saw, or without usable depth at all. No information about absence:
#     its detections are used, no misses are counted.
uint8 COVERAGE_FULL=0
uint8 COVERAGE_PARTIAL=1
Header header
Detection[] detections
uint8 coverage
