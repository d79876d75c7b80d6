#include <eunoe/core/atomic_file.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace eunoe::core
{
void write_file_atomically(const std::string &path, const std::string &content)
{
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write '" + tmp + "'");
  std::size_t done = 0;
  while (done < content.size())
  {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w <= 0)
    {
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("write failed for '" + tmp + "'");
    }
    done += static_cast<std::size_t>(w);
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

void create_directories(const std::string &path)
{
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec)
    throw std::runtime_error("cannot create the directory '" + path + "': " + ec.message());
}
} // namespace eunoe::core
