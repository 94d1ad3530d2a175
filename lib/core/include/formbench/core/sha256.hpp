#pragma once
// SHA-256 (FIPS 180-4): the checksum of every record and cache entry formbench writes
// (formbench/core/checksum.hpp). A file's corruption (bit rot, a half-synced copy, an edit) changes
// it with overwhelming probability; unlike the 64-bit FNV config digest it is also collision-resistant.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace formbench {

/// Incremental SHA-256: update() any number of times, then digest() once.
class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  /// The 32-byte digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> digest();

 private:
  void compress(const std::uint8_t* block);
  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_bytes_ = 0;
};

/// The SHA-256 of `bytes` as 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace formbench
