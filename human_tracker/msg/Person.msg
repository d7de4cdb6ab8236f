# One fused person track.
uint32 id                       # stable track id
geometry_msgs/Point position    # m, in the enclosing People header's frame
geometry_msgs/Vector3 velocity  # m/s, same frame
float64[16] covariance          # row-major 4x4 over (x, y, vx, vy); m^2, m^2/s, m^2/s^2
float32 confidence              # 0..1
uint8 sources                   # bit mask of Detection.SOURCE_* that have updated this track
bool is_static                  # speed below the static threshold (with hysteresis)
