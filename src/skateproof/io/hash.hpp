#pragma once
/// FNV-1a (64 bit) and its fixed-width hexadecimal spelling: the staleness hints and record
/// checksums of the file formats. Not a security measure: a certificate is judged by its
/// values, never by a hash. (The independent checker keeps its own copy by design.)
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace skateproof::io {

inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnvOffset) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// 16 lower-case hex digits, zero-padded.
inline std::string hex64(std::uint64_t x) {
  char b[16];
  auto [end, ec] = std::to_chars(b, b + 16, x, 16);
  const auto n = static_cast<std::size_t>(end - b);
  return std::string(16 - n, '0') + std::string(b, n);
}

/// The inverse of hex64: exactly 16 hex digits, else nullopt.
inline std::optional<std::uint64_t> parse_hex64(std::string_view s) {
  if (s.size() != 16) return std::nullopt;
  std::uint64_t x = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x, 16);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  for (const char c : s)
    if (c >= 'A' && c <= 'F') return std::nullopt;
  return x;
}

}  // namespace skateproof::io
