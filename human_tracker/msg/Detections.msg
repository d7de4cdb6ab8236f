# All detections of one sensor frame (one scan, one image); stamp = measurement time.
Header header
Detection[] detections
