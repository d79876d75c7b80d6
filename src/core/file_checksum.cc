#include <eunoe/core/file_checksum.h>

#include <cstdio>
#include <fstream>
#include <vector>

namespace eunoe::core
{
std::uint64_t fnv1a(const char *data, const std::size_t n, std::uint64_t h)
{
  constexpr std::uint64_t prime = 1099511628211ull;
  for (std::size_t i = 0; i < n; ++i)
  {
    h ^= static_cast<unsigned char>(data[i]);
    h *= prime;
  }
  return h;
}

bool file_checksum(const std::string &path, std::uint64_t &size, std::uint64_t &hash)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  std::vector<char> buffer(1 << 20);
  size = 0;
  hash = fnv1a_offset;
  while (in)
  {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    hash = fnv1a(buffer.data(), n, hash);
    size += n;
  }
  return in.eof() && !in.bad();
}

std::string hex_u64(const std::uint64_t v)
{
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string hex_double(const double v)
{
  char b[64];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}
} // namespace eunoe::core
