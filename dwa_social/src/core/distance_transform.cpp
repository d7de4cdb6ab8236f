#include "dwa_social/core/distance_transform.h"

#include <cmath>
#include <limits>

namespace dwa_social
{
namespace core
{
namespace
{
constexpr float kInf = 1e20f;

// 1-D squared distance transform of f (n samples) into d (Felzenszwalb & Huttenlocher, lower envelope
// of parabolas).
void transform1d(const float* f, int n, float* d, int* v, float* z)
{
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q)
  {
    if (f[q] >= kInf)
      continue;
    while (true)
    {
      const int p = v[k];
      if (f[p] >= kInf)
      {
        // an "infinite" parabola at the envelope's start is replaced outright
        v[k] = q;
        z[k] = -kInf;
        z[k + 1] = kInf;
        break;
      }
      const float s = ((f[q] + q * q) - (f[p] + p * p)) / (2.0f * (q - p));
      if (s <= z[k])
      {
        if (k == 0)
        {
          v[0] = q;
          z[0] = -kInf;
          z[1] = kInf;
          break;
        }
        --k;
        continue;
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = kInf;
      break;
    }
  }
  k = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[k + 1] < q)
      ++k;
    const int p = v[k];
    d[q] = f[p] >= kInf ? kInf : (q - p) * (q - p) + f[p];
  }
}
}  // namespace

void DistanceTransform::compute(const std::vector<std::uint8_t>& seeds, unsigned size_x, unsigned size_y,
                                double resolution)
{
  size_x_ = size_x;
  size_y_ = size_y;
  const std::size_t n = static_cast<std::size_t>(size_x) * size_y;
  dist_.assign(n, kInf);
  has_seeds_ = false;
  for (std::size_t i = 0; i < n && i < seeds.size(); ++i)
  {
    if (seeds[i])
    {
      dist_[i] = 0.0f;
      has_seeds_ = true;
    }
  }
  if (!has_seeds_ || n == 0)
  {
    dist_.assign(n, std::numeric_limits<float>::infinity());
    return;
  }
  const unsigned m = size_x > size_y ? size_x : size_y;
  f_.resize(m);
  d_.resize(m);
  z_.resize(m + 1);
  v_.resize(m);
  // columns (along y)
  for (unsigned i = 0; i < size_x; ++i)
  {
    for (unsigned j = 0; j < size_y; ++j)
      f_[j] = dist_[j * size_x + i];
    transform1d(f_.data(), static_cast<int>(size_y), d_.data(), v_.data(), z_.data());
    for (unsigned j = 0; j < size_y; ++j)
      dist_[j * size_x + i] = d_[j];
  }
  // rows (along x), then squared cells -> metres
  const float res = static_cast<float>(resolution);
  for (unsigned j = 0; j < size_y; ++j)
  {
    float* row = &dist_[j * size_x];
    transform1d(row, static_cast<int>(size_x), d_.data(), v_.data(), z_.data());
    for (unsigned i = 0; i < size_x; ++i)
      row[i] = d_[i] >= kInf ? std::numeric_limits<float>::infinity() : std::sqrt(d_[i]) * res;
  }
}

}  // namespace core
}  // namespace dwa_social
