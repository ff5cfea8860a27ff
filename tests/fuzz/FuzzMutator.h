// Deterministic byte mutations for the in-tree fuzz driver (FuzzDriver.cpp).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace retrace::fuzz {

using Bytes = std::vector<std::uint8_t>;

/// Mutates inputs the way a coverage-blind fuzzer can still find parser bugs: bit flips, random
/// and "interesting" bytes and integers (0, 0xFF, 0x7F, 0x80, INT_MAX, huge lengths), inserted,
/// deleted, duplicated and repeated chunks, numbers and tokens of text formats (nan, 1e308,
/// "\u0000", duplicate keys), deep nesting ("[[[[", "{\"a\":", "- - -") and splices of two
/// inputs. The same seed gives the same sequence of inputs on every machine.
class FuzzMutator {
 public:
  explicit FuzzMutator(std::uint64_t seed, std::size_t maxLength)
      : rng_(seed), maxLength_(maxLength) {}

  /// `input` changed by one to five stacked mutations; `other` is a second input for splicing.
  Bytes mutate(const Bytes& input, const Bytes& other);

  /// A uniformly chosen integer in [0, n), n > 0.
  std::size_t below(std::size_t n) { return std::size_t(rng_() % n); }

 private:
  void mutateOnce(Bytes& data, const Bytes& other);
  void insert(Bytes& data, std::size_t at, const Bytes& chunk);
  void insert(Bytes& data, std::size_t at, const std::string& text);
  void overwrite(Bytes& data, std::size_t at, const Bytes& chunk);
  void insertNesting(Bytes& data);
  void replaceNumber(Bytes& data);
  void repeatChunk(Bytes& data);

  std::mt19937_64 rng_;
  std::size_t maxLength_;
};

}  // namespace retrace::fuzz
