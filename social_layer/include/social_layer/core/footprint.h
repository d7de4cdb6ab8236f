// Robot footprint: a polygon in the robot frame (metres) or a circle of robot_radius, with the
// inscribed and circumscribed radii that inflation and planners need. Parsing follows costmap_2d's
// footprint string "[[x1, y1], [x2, y2], ...]".
#pragma once

#include <string>
#include <vector>

namespace social_layer
{
namespace core
{
struct Point2
{
  double x = 0.0;
  double y = 0.0;
};

struct Footprint
{
  std::vector<Point2> polygon;  // robot frame, m, counter-clockwise or clockwise
  double inscribed_radius = 0.0;  // m, largest circle around the origin inside the polygon
  double circumscribed_radius = 0.0;  // m, smallest circle around the origin containing it
};

//! Footprint from a polygon (>= 3 points). @throws std::invalid_argument naming "footprint".
Footprint makeFootprint(const std::vector<Point2>& polygon);
//! Footprint of a circle of `radius` (m) approximated by `n` vertices. @throws for radius <= 0.
Footprint makeCircularFootprint(double radius, int n = 16);
//! Parse costmap_2d's footprint string. @throws std::invalid_argument naming "footprint".
std::vector<Point2> parseFootprintString(const std::string& text);
//! Grow each vertex away from the origin by `padding` (m), as costmap_2d's footprint_padding.
std::vector<Point2> padFootprint(const std::vector<Point2>& polygon, double padding);
//! The robot's footprint as costmap_2d builds it from its parameters: the polygon `footprint_string`
//! (costmap_2d's "[[x, y], ...]") when not empty, else a circle of `robot_radius`; either grown by
//! `padding` (footprint_padding, m, >= 0): costmap_2d pads the radius footprint too. A padded circle
//! stays a circle of robot_radius + padding (round: the centre-cell collision test still applies), and
//! the padding covers the costmap's discretisation (a wall cell is marked lethal wherever in it the wall
//! lies). @throws std::invalid_argument naming "footprint", "robot_radius" or "footprint_padding".
Footprint makeRobotFootprint(const std::string& footprint_string, double robot_radius, double padding);
//! Polygon placed at pose (x, y, yaw) in the world frame.
std::vector<Point2> transformFootprint(double x, double y, double yaw, const std::vector<Point2>& polygon);
//! Point-in-polygon test (even-odd rule).
bool pointInPolygon(const std::vector<Point2>& polygon, double px, double py);

}  // namespace core
}  // namespace social_layer
