# One detected person (or leg pair) from one sensor, in the frame of the enclosing Detections header.
uint8 SOURCE_LIDAR=1
uint8 SOURCE_CAMERA=2

geometry_msgs/Point position   # m, in header.frame_id (z is 0 for LiDAR detections)
float64[4] covariance          # row-major 2x2 over (x, y), m^2
float32 confidence             # 0..1
uint8 source                   # SOURCE_LIDAR or SOURCE_CAMERA
