// Benchmark of the layered costmap: median (and p95) update time of
//  (a) the social layer alone, 10 people, 6x6 m rolling map at 0.05 m,
//  (b) the social layer alone, 100 people, 40x40 m map at 0.05 m,
//  (c) the full local stack (static + obstacle + social + inflation), 6x6 m, 768-beam scan, 10 people.
// Prints a markdown table. Single thread. Usage: bench_costmap [repetitions]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "social_layer/core/inflation_layer.h"
#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/obstacle_layer.h"
#include "social_layer/core/social_layer.h"
#include "social_layer/core/static_layer.h"

using namespace social_layer::core;
using Clock = std::chrono::steady_clock;

namespace
{
std::vector<PersonState> randomPeople(int n, double half_extent, std::mt19937& rng)
{
  std::uniform_real_distribution<double> pos(-half_extent, half_extent), heading(-M_PI, M_PI), speed(0.0, 1.4);
  std::vector<PersonState> people;
  for (int i = 0; i < n; ++i)
  {
    const double s = i % 2 == 0 ? 0.0 : speed(rng);  // half standing, half walking
    const double h = heading(rng);
    people.push_back({ pos(rng), pos(rng), s * std::cos(h), s * std::sin(h) });
  }
  return people;
}

struct Stats
{
  double median_ms, p95_ms;
};

template <class F>
Stats timeIt(int reps, F&& f)
{
  std::vector<double> t;
  for (int k = 0; k < reps; ++k)
  {
    const auto t0 = Clock::now();
    f(k);
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return { t[t.size() / 2], t[std::min(t.size() - 1, static_cast<std::size_t>(0.95 * t.size()))] };
}
}  // namespace

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::max(5, std::atoi(argv[1])) : 200;
  std::mt19937 rng(42);
  double now = 0.0;
  auto clock = [&now] { return now; };
  std::printf("| case | cells | median ms | p95 ms |\n|---|---|---|---|\n");

  {  // (a)
    LayeredCostmap lcm(true, false);
    lcm.resizeMap(120, 120, 0.05, -3.0, -3.0);
    auto social = std::make_shared<SocialLayer>(SocialLayerParams(), clock);
    lcm.addLayer(social);
    auto people = randomPeople(10, 2.5, rng);
    const Stats s = timeIt(reps, [&](int k) {
      for (auto& p : people)
        p.x += 0.01 * ((k % 2) ? 1 : -1);  // people move: every cycle repaints
      social->setPeople(people, now);
      lcm.updateMap(0.0, 0.0, 0.0);
    });
    std::printf("| (a) social layer, 10 people, 6x6 m rolling @ 0.05 m | 14400 | %.3f | %.3f |\n", s.median_ms, s.p95_ms);
  }
  {  // (b)
    LayeredCostmap lcm(false, false);
    lcm.resizeMap(800, 800, 0.05, -20.0, -20.0);
    auto social = std::make_shared<SocialLayer>(SocialLayerParams(), clock);
    lcm.addLayer(social);
    auto people = randomPeople(100, 19.0, rng);
    const Stats s = timeIt(std::max(5, reps / 10), [&](int k) {
      for (auto& p : people)
        p.x += 0.01 * ((k % 2) ? 1 : -1);
      social->setPeople(people, now);
      lcm.updateMap(0.0, 0.0, 0.0);
    });
    std::printf("| (b) social layer, 100 people, 40x40 m @ 0.05 m | 640000 | %.3f | %.3f |\n", s.median_ms, s.p95_ms);
  }
  {  // (c)
    LayeredCostmap lcm(true, false);
    lcm.resizeMap(120, 120, 0.05, -3.0, -3.0);
    lcm.setFootprint(makeCircularFootprint(0.2));
    OccupancyMap map;  // a 20x20 m room with a few walls
    map.width = map.height = 400;
    map.resolution = 0.05;
    map.origin_x = map.origin_y = -10.0;
    map.data.assign(400 * 400, 0);
    for (int i = 0; i < 400; ++i)
    {
      map.data[i] = map.data[399 * 400 + i] = map.data[i * 400] = map.data[i * 400 + 399] = 100;
      if (i > 150 && i < 250)
        map.data[230 * 400 + i] = 100;
    }
    auto stat = std::make_shared<StaticLayer>(StaticLayerParams());
    stat->setMap(map);
    auto obstacles = std::make_shared<ObstacleLayer>(ObstacleLayerParams());
    auto social = std::make_shared<SocialLayer>(SocialLayerParams(), clock);
    auto inflation = std::make_shared<InflationLayer>(InflationLayerParams());
    lcm.addLayer(stat);
    lcm.addLayer(obstacles);
    lcm.addLayer(social);
    lcm.addLayer(inflation);
    auto people = randomPeople(10, 2.5, rng);
    std::uniform_real_distribution<float> range(0.5f, 4.0f);
    std::vector<float> ranges(768);
    const Stats s = timeIt(reps, [&](int k) {
      for (auto& r : ranges)
        r = range(rng);
      obstacles->addObservation(scanToObservation(ranges, -3 * M_PI / 4, 1.5 * M_PI / 767, 0.05, 11.0, false,
                                                  0.01 * k, 0.0, 0.0, 2.5, 3.0),
                                now);
      social->setPeople(people, now);
      lcm.updateMap(0.01 * k, 0.0, 0.0);
    });
    std::printf("| (c) static+obstacle+social+inflation, 768-beam scan, 10 people, 6x6 m @ 0.05 m | 14400 | %.3f | %.3f |\n",
                s.median_ms, s.p95_ms);
  }
  return 0;
}
