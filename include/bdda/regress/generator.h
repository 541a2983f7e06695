// The campaign's case generator (docs/regress.md "Cases"): case k of seed S depends only on
// (S, k), so shards, single runs and replays make the same cases.
#pragma once

#include <cstdint>

#include "bdda/regress/case.h"

namespace bdda::regress {

// A small, portable random stream (splitmix64; std:: distributions differ between libraries).
class Random {
 public:
  explicit Random(std::uint64_t state) : state_(state) {}
  std::uint64_t next();
  std::int64_t uniform(std::int64_t lo, std::int64_t hi);  // inclusive
  double real(double lo, double hi);                       // [lo, hi)
  bool chance(double p);

 private:
  std::uint64_t state_;
};

// The stream of case k: splitmix64 of S and k mixed, independent of every other case.
Random case_stream(std::uint64_t seed, std::uint64_t k);

Case generate_case(std::uint64_t seed, std::uint64_t k);

// Shard i of n (0 <= i < n) runs the cases k with k mod n = i (docs/regress.md).
bool in_shard(std::uint64_t k, std::uint64_t shard, std::uint64_t shards);

}  // namespace bdda::regress
