#pragma once
// The optimizer's own pseudo-random numbers (docs/model.md section 9: a run with the same seed is
// bit-identical for any number of threads). The standard distributions
// (std::uniform_real_distribution, std::uniform_int_distribution) are implementation-defined, so
// the genetic algorithm never uses them; everything here is specified to the bit and gives the
// same sequence with any compiler and standard library:
//   - splitMix64: Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
//     OOPSLA 2014 (the finaliser is Stafford's "Mix13" variant of the MurmurHash3 finaliser);
//   - Rng: xoshiro256** 1.0, Blackman & Vigna, "Scrambled linear pseudorandom number
//     generators", ACM TOMS 47(4), 2021, its 256-bit state filled by splitMix64 from the seed;
//   - uniform01: the top 53 bits of one output times 2^-53, so every value is a multiple of 2^-53
//     in [0, 1);
//   - below(n): uniform in [0, n) by rejection of the lowest (2^64 mod n) outputs, then mod n:
//     no modulo bias for any n.
// Streams: streamSeed(seed, generation, index) hashes the triple with chained splitMix64
// finalisers, so that every individual of every generation draws from its own generator and the
// draws do not depend on the order in which anything else was computed.
#include <array>
#include <cstdint>

namespace rotorstudio::optim {

// One SplitMix64 step: advances `state` by the golden-ratio increment and returns its mix.
std::uint64_t splitMix64(std::uint64_t& state);

// The seed of the stream for (seed, generation, index); distinct triples give unrelated seeds.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t generation, std::uint64_t index);

class Rng {
 public:
  using result_type = std::uint64_t;

  // The state is four successive splitMix64 outputs starting from `seed`.
  explicit Rng(std::uint64_t seed);
  // A generator with the given raw state (not all zero, else std::invalid_argument): for tests
  // against the reference sequence.
  static Rng fromState(const std::array<std::uint64_t, 4>& state);
  // The generator of streamSeed(seed, generation, index).
  static Rng stream(std::uint64_t seed, std::uint64_t generation, std::uint64_t index);

  // The next 64-bit output of xoshiro256**.
  std::uint64_t next();
  result_type operator()() { return next(); }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return UINT64_MAX; }

  // Uniform in [0, 1): (next() >> 11) * 2^-53.
  double uniform01();
  // Uniform in [a, b] for finite a <= b: a + (b - a) uniform01(), kept <= b against rounding.
  double uniform(double a, double b);
  // Uniform integer in [0, n) without modulo bias; n must be positive (std::invalid_argument).
  std::uint64_t below(std::uint64_t n);

  const std::array<std::uint64_t, 4>& state() const { return state_; }

 private:
  Rng() = default;
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace rotorstudio::optim
