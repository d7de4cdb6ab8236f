// Exact Euclidean distance transform of a grid (Felzenszwalb & Huttenlocher 2012): for every cell the
// distance (m, between cell centres) to the nearest seed cell. Computed once per control cycle for
// obstacle clearance (seeds = lethal cells) and for the distance to the global plan (seeds = path cells).
#pragma once

#include <cstdint>
#include <vector>

namespace dwa_social
{
namespace core
{
class DistanceTransform
{
public:
  //! Recompute for a size_x x size_y grid; seeds[i] != 0 marks seed cell i (row-major). Buffers are
  //! reused between calls. Cells are +inf when there is no seed at all.
  void compute(const std::vector<std::uint8_t>& seeds, unsigned size_x, unsigned size_y, double resolution);

  unsigned sizeX() const { return size_x_; }
  unsigned sizeY() const { return size_y_; }
  //! Distance (m) at cell (i, j); no bounds check.
  float at(unsigned i, unsigned j) const { return dist_[j * size_x_ + i]; }
  bool hasSeeds() const { return has_seeds_; }

private:
  unsigned size_x_ = 0;
  unsigned size_y_ = 0;
  bool has_seeds_ = false;
  std::vector<float> dist_;  // m
  // scratch of the 1-D transform
  std::vector<float> f_, d_, z_;
  std::vector<int> v_;
};

}  // namespace core
}  // namespace dwa_social
