#include "tests/fuzz/FuzzMutator.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <iterator>

namespace retrace::fuzz {

namespace {

/// Integers that sit on the edges parsers get wrong, in every width and both byte orders.
constexpr std::array<std::uint64_t, 14> kInterestingIntegers = {0u,
                                                                1u,
                                                                0x7Fu,
                                                                0x80u,
                                                                0xFFu,
                                                                0x7FFFu,
                                                                0x8000u,
                                                                0xFFFFu,
                                                                0x7FFFFFFFu,
                                                                0x80000000u,
                                                                0xFFFFFFFFu,
                                                                0x100000000u,
                                                                0x7FFFFFFFFFFFFFFFu,
                                                                0xFFFFFFFFFFFFFFFFu};

/// Text that breaks number, string and structure handling in JSON, YAML and XML.
const char* const kTokens[] = {"0",
                               "-0",
                               "-1",
                               "1e308",
                               "-1e308",
                               "1e-320",
                               "nan",
                               "NaN",
                               "inf",
                               "-inf",
                               ".inf",
                               ".nan",
                               "99999999999999999999",
                               "2147483648",
                               "-2147483649",
                               "null",
                               "true",
                               "[]",
                               "{}",
                               "\"\"",
                               "\\u0000",
                               "\\ud800",
                               "\"a\": 1, \"a\": 2",
                               ",",
                               ":",
                               "\"",
                               "\\",
                               "\n",
                               "%YAML:1.0\n",
                               "<?xml version=\"1.0\"?>",
                               "!!binary ",
                               "&a *a"};

/// Openers whose repetition nests a document deeply.
const char* const kNesting[] = {"[", "{\"a\":", "- ", "<a>", "{a: ", "[{\"b\":"};

/// Nesting depths: shallow, deep enough to overflow a recursive parser, and in between.
constexpr std::array<std::size_t, 7> kDepths = {2, 16, 256, 4096, 20000, 50000, 100000};

}  // namespace

Bytes FuzzMutator::mutate(const Bytes& input, const Bytes& other) {
  Bytes data = input;
  const std::size_t count = 1 + below(5);
  for (std::size_t i = 0; i < count; ++i) mutateOnce(data, other);
  if (data.size() > maxLength_) data.resize(maxLength_);
  return data;
}

void FuzzMutator::insert(Bytes& data, std::size_t at, const Bytes& chunk) {
  data.insert(data.begin() + std::ptrdiff_t(std::min(at, data.size())), chunk.begin(), chunk.end());
}

void FuzzMutator::insert(Bytes& data, std::size_t at, const std::string& text) {
  insert(data, at, Bytes(text.begin(), text.end()));
}

void FuzzMutator::overwrite(Bytes& data, std::size_t at, const Bytes& chunk) {
  for (std::size_t i = 0; i < chunk.size(); ++i) {
    if (at + i < data.size())
      data[at + i] = chunk[i];
    else
      data.push_back(chunk[i]);
  }
}

void FuzzMutator::insertNesting(Bytes& data) {
  const std::string opener = kNesting[below(std::size(kNesting))];
  const std::size_t depth = kDepths[below(kDepths.size())];
  std::string text;
  text.reserve(std::min(opener.size() * depth, maxLength_));
  for (std::size_t i = 0; i < depth && text.size() < maxLength_; ++i) text += opener;
  insert(data, data.empty() ? 0 : below(data.size() + 1), text);
}

void FuzzMutator::replaceNumber(Bytes& data) {
  // The digits (with sign, point and exponent) around a random digit, replaced by a token.
  std::vector<std::size_t> digits;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (std::isdigit(data[i])) digits.push_back(i);
  if (digits.empty()) return;
  std::size_t begin = digits[below(digits.size())];
  std::size_t end = begin;
  auto numeric = [](std::uint8_t c) {
    return std::isdigit(c) || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  };
  while (begin > 0 && numeric(data[begin - 1])) --begin;
  while (end < data.size() && numeric(data[end])) ++end;
  data.erase(data.begin() + std::ptrdiff_t(begin), data.begin() + std::ptrdiff_t(end));
  insert(data, begin, std::string(kTokens[below(16)]));
}

void FuzzMutator::repeatChunk(Bytes& data) {
  if (data.empty()) return;
  const std::size_t at = below(data.size());
  const std::size_t length = 1 + below(std::min<std::size_t>(data.size() - at, 64));
  const Bytes chunk(data.begin() + std::ptrdiff_t(at), data.begin() + std::ptrdiff_t(at + length));
  const std::size_t times = std::size_t(1) << below(12);  // 1 .. 2048 copies
  Bytes repeated;
  for (std::size_t i = 0; i < times && repeated.size() < maxLength_; ++i)
    repeated.insert(repeated.end(), chunk.begin(), chunk.end());
  insert(data, at, repeated);
}

void FuzzMutator::mutateOnce(Bytes& data, const Bytes& other) {
  const std::size_t size = data.size();
  switch (below(12)) {
    case 0:  // flip a bit
      if (size) data[below(size)] ^= std::uint8_t(1u << below(8));
      break;
    case 1:  // set a random byte
      if (size) data[below(size)] = std::uint8_t(below(256));
      break;
    case 2: {  // insert random bytes
      Bytes chunk(1 + below(8));
      for (auto& b : chunk) b = std::uint8_t(below(256));
      insert(data, below(size + 1), chunk);
      break;
    }
    case 3:  // delete a range
      if (size) {
        const std::size_t at = below(size);
        const std::size_t length = 1 + below(std::min<std::size_t>(size - at, 128));
        data.erase(data.begin() + std::ptrdiff_t(at), data.begin() + std::ptrdiff_t(at + length));
      }
      break;
    case 4:  // duplicate or repeat a chunk
      repeatChunk(data);
      break;
    case 5: {  // an interesting integer, 1, 2, 4 or 8 bytes, either byte order
      const std::uint64_t value = kInterestingIntegers[below(kInterestingIntegers.size())];
      const std::size_t width = std::size_t(1) << below(4);
      const bool bigEndian = below(2) == 0;
      Bytes chunk(width);
      for (std::size_t i = 0; i < width; ++i) {
        const std::size_t shift = 8 * (bigEndian ? width - 1 - i : i);
        chunk[i] = std::uint8_t(shift < 64 ? value >> shift : 0);
      }
      if (below(2) && size)
        overwrite(data, below(size), chunk);
      else
        insert(data, below(size + 1), chunk);
      break;
    }
    case 6:  // a token of a text format
      insert(data, below(size + 1), std::string(kTokens[below(std::size(kTokens))]));
      break;
    case 7:
      replaceNumber(data);
      break;
    case 8:
      insertNesting(data);
      break;
    case 9:  // splice: a prefix of this input and a suffix of the other
      if (!other.empty()) {
        data.resize(below(size + 1));
        const std::size_t from = below(other.size());
        data.insert(data.end(), other.begin() + std::ptrdiff_t(from), other.end());
      }
      break;
    case 10:  // copy a chunk of the input over another place of it
      if (size > 1) {
        const std::size_t from = below(size);
        const std::size_t length = 1 + below(std::min<std::size_t>(size - from, 32));
        overwrite(data, below(size),
                  Bytes(data.begin() + std::ptrdiff_t(from),
                        data.begin() + std::ptrdiff_t(from + length)));
      }
      break;
    default:  // truncate
      if (size) data.resize(below(size));
      break;
  }
}

}  // namespace retrace::fuzz
