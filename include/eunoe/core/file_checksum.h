#pragma once
// Size and FNV-1a checksum of checkpoint files: a restart compares them with the values
// its header recorded, so that a missing, truncated or corrupt file is found before any
// library reads it.

#include <cstddef>
#include <cstdint>
#include <string>

namespace eunoe::core
{
constexpr std::uint64_t fnv1a_offset = 1469598103934665603ull;

/// FNV-1a (64 bit) of @p n bytes, continuing from @p h.
std::uint64_t fnv1a(const char *data, std::size_t n, std::uint64_t h = fnv1a_offset);

/// Size and FNV-1a checksum of a file; false when it cannot be opened or read.
bool file_checksum(const std::string &path, std::uint64_t &size, std::uint64_t &hash);

/// A 64-bit value as 16 hexadecimal digits.
std::string hex_u64(std::uint64_t v);
/// A double as a hexadecimal float (%a): read back exactly by strtod.
std::string hex_double(double v);
} // namespace eunoe::core
