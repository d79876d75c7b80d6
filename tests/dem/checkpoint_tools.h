#pragma once
// The contact histories of a checkpoint, keyed by (particle id, partner id; walls:
// -1 - wall index), and their comparison between two runs.

#include <eunoe/dem/io/checkpoint.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <utility>

namespace eunoe::dem::testing
{
using HistoryMap = std::map<std::pair<std::int64_t, std::int64_t>, Vec3>;

inline HistoryMap histories_in_checkpoint(const std::string &file)
{
  ParticleStorage p;
  RecordTable r;
  read_checkpoint(file, p, r, [](const Vec3 &) { return true; });
  HistoryMap m;
  for (unsigned int k = 0; k < p.n_owned; ++k)
    for (std::uint32_t q = r.offset[k]; q < r.offset[k + 1]; ++q)
      m[{p.id[k], r.rec[q].partner}] = r.rec[q].overlap;
  return m;
}

struct HistoryComparison
{
  unsigned long only_in_a = 0, only_in_b = 0, common = 0;
  double max_difference = 0; ///< largest |h_a - h_b| over the contacts in both (m)
  double max_norm = 0;       ///< largest |h_a| (m), the scale of the differences
};

inline HistoryComparison compare_histories(const HistoryMap &a, const HistoryMap &b)
{
  HistoryComparison c;
  for (const auto &[key, h] : a)
  {
    c.max_norm = std::max(c.max_norm, norm(h));
    const auto it = b.find(key);
    if (it == b.end())
      ++c.only_in_a;
    else
    {
      ++c.common;
      c.max_difference = std::max(c.max_difference, norm(h - it->second));
    }
  }
  for (const auto &kv : b)
    if (a.find(kv.first) == a.end())
      ++c.only_in_b;
  return c;
}

inline void print(const std::string &what, const HistoryComparison &c)
{
  std::cout << what << ": " << c.common << " contact histories in both, " << c.only_in_a
            << " only in the first, " << c.only_in_b
            << " only in the second; largest difference " << c.max_difference
            << " m (largest history " << c.max_norm << " m)\n";
}
} // namespace eunoe::dem::testing
