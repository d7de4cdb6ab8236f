// Robot footprint geometry (see footprint.h).
#include "social_layer/core/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace social_layer
{
namespace core
{
namespace
{
double distanceToSegment(double px, double py, const Point2& a, const Point2& b)
{
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}
}  // namespace

Footprint makeFootprint(const std::vector<Point2>& polygon)
{
  if (polygon.size() < 3)
    throw std::invalid_argument("footprint needs at least 3 points, got " + std::to_string(polygon.size()));
  for (const auto& p : polygon)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("footprint has a non-finite coordinate");
  Footprint fp;
  fp.polygon = polygon;
  fp.inscribed_radius = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    fp.inscribed_radius = std::min(fp.inscribed_radius, distanceToSegment(0.0, 0.0, a, b));
    fp.circumscribed_radius = std::max(fp.circumscribed_radius, std::hypot(a.x, a.y));
  }
  if (!pointInPolygon(polygon, 0.0, 0.0))
    fp.inscribed_radius = 0.0;
  return fp;
}

Footprint makeCircularFootprint(double radius, int n)
{
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("robot_radius must be > 0 m, got " + std::to_string(radius));
  std::vector<Point2> poly;
  poly.reserve(n);
  for (int k = 0; k < n; ++k)
  {
    const double a = 2.0 * M_PI * k / n;
    poly.push_back({ radius * std::cos(a), radius * std::sin(a) });
  }
  Footprint fp = makeFootprint(poly);
  // The polygon approximates the circle: report the circle's radii.
  fp.inscribed_radius = radius;
  fp.circumscribed_radius = radius;
  return fp;
}

Footprint makeRobotFootprint(const std::string& footprint_string, double robot_radius, double padding)
{
  if (!(padding >= 0.0) || !std::isfinite(padding))
    throw std::invalid_argument("footprint_padding must be >= 0 m, got " + std::to_string(padding));
  if (footprint_string.empty())
  {
    if (!(robot_radius > 0.0) || !std::isfinite(robot_radius))
      throw std::invalid_argument("robot_radius must be > 0 m, got " + std::to_string(robot_radius));
    return makeCircularFootprint(robot_radius + padding);
  }
  return makeFootprint(padFootprint(parseFootprintString(footprint_string), padding));
}

std::vector<Point2> parseFootprintString(const std::string& text)
{
  // Accept "[[x, y], [x, y], ...]" with any whitespace.
  std::vector<double> numbers;
  int depth = 0;
  std::string token;
  auto flush = [&]() {
    if (token.empty())
      return;
    std::istringstream is(token);
    double v;
    if (!(is >> v) || !is.eof())
      throw std::invalid_argument("footprint: cannot parse number '" + token + "' in \"" + text + "\"");
    numbers.push_back(v);
    token.clear();
  };
  for (char c : text)
  {
    if (c == '[')
    {
      ++depth;
    }
    else if (c == ']')
    {
      flush();
      --depth;
    }
    else if (c == ',')
    {
      flush();
    }
    else if (!std::isspace(static_cast<unsigned char>(c)))
    {
      token.push_back(c);
    }
    if (depth < 0 || depth > 2)
      throw std::invalid_argument("footprint: malformed brackets in \"" + text + "\"");
  }
  flush();
  if (depth != 0 || numbers.size() % 2 != 0)
    throw std::invalid_argument("footprint: expected [[x, y], ...] pairs in \"" + text + "\"");
  std::vector<Point2> poly;
  for (std::size_t i = 0; i < numbers.size(); i += 2)
    poly.push_back({ numbers[i], numbers[i + 1] });
  if (poly.size() < 3)
    throw std::invalid_argument("footprint needs at least 3 points in \"" + text + "\"");
  return poly;
}

std::vector<Point2> padFootprint(const std::vector<Point2>& polygon, double padding)
{
  std::vector<Point2> out;
  out.reserve(polygon.size());
  for (const auto& p : polygon)
  {
    const double sx = p.x > 0 ? 1.0 : (p.x < 0 ? -1.0 : 0.0);
    const double sy = p.y > 0 ? 1.0 : (p.y < 0 ? -1.0 : 0.0);
    out.push_back({ p.x + sx * padding, p.y + sy * padding });
  }
  return out;
}

std::vector<Point2> transformFootprint(double x, double y, double yaw, const std::vector<Point2>& polygon)
{
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<Point2> out;
  out.reserve(polygon.size());
  for (const auto& p : polygon)
    out.push_back({ x + c * p.x - s * p.y, y + s * p.x + c * p.y });
  return out;
}

bool pointInPolygon(const std::vector<Point2>& polygon, double px, double py)
{
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if (((a.y > py) != (b.y > py)) && (px < (b.x - a.x) * (py - a.y) / (b.y - a.y) + a.x))
      inside = !inside;
  }
  return inside;
}

}  // namespace core
}  // namespace social_layer
