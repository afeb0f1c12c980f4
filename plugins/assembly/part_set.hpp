#pragma once
// A set of an assembly's parts, as a fixed bit set: enumerating and sampling states is set algebra
// (unions, differences, the lowest member), which words of bits do in a few instructions.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace vp::assembly {

class PartSet {
 public:
  static constexpr int kCapacity = 256;  // parts an assembly may have

  void insert(int part) { words_[word(part)] |= bit(part); }
  void erase(int part) { words_[word(part)] &= ~bit(part); }
  void toggle(int part) { words_[word(part)] ^= bit(part); }
  [[nodiscard]] bool contains(int part) const { return (words_[word(part)] & bit(part)) != 0; }
  [[nodiscard]] bool empty() const {
    for (std::uint64_t w : words_) {
      if (w != 0) return false;
    }
    return true;
  }
  [[nodiscard]] int size() const {
    int n = 0;
    for (std::uint64_t w : words_) n += std::popcount(w);
    return n;
  }
  // The lowest part in the set, or -1 when it is empty.
  [[nodiscard]] int first() const {
    for (std::size_t i = 0; i < kWords; ++i) {
      if (words_[i] != 0) return static_cast<int>(i * 64) + std::countr_zero(words_[i]);
    }
    return -1;
  }
  // Calls f(part) for each part, lowest first.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < kWords; ++i) {
      for (std::uint64_t w = words_[i]; w != 0; w &= w - 1) f(static_cast<int>(i * 64) + std::countr_zero(w));
    }
  }

  PartSet& operator|=(const PartSet& o) {
    for (std::size_t i = 0; i < kWords; ++i) words_[i] |= o.words_[i];
    return *this;
  }
  PartSet& operator&=(const PartSet& o) {
    for (std::size_t i = 0; i < kWords; ++i) words_[i] &= o.words_[i];
    return *this;
  }
  // The parts of this set that are not in `o`.
  PartSet& operator-=(const PartSet& o) {
    for (std::size_t i = 0; i < kWords; ++i) words_[i] &= ~o.words_[i];
    return *this;
  }
  friend PartSet operator|(PartSet a, const PartSet& b) { return a |= b; }
  friend PartSet operator&(PartSet a, const PartSet& b) { return a &= b; }
  friend PartSet operator-(PartSet a, const PartSet& b) { return a -= b; }
  friend bool operator==(const PartSet&, const PartSet&) = default;

  [[nodiscard]] std::size_t hash() const {
    std::size_t h = 0;
    for (std::uint64_t w : words_) h = h * 0x9E3779B97F4A7C15ULL + std::hash<std::uint64_t>{}(w);
    return h;
  }

 private:
  static constexpr std::size_t kWords = kCapacity / 64;
  static std::size_t word(int part) { return static_cast<std::size_t>(part) / 64; }
  static std::uint64_t bit(int part) { return std::uint64_t{1} << (static_cast<unsigned>(part) % 64); }

  std::array<std::uint64_t, kWords> words_{};
};

struct PartSetHash {
  std::size_t operator()(const PartSet& s) const { return s.hash(); }
};

}  // namespace vp::assembly
