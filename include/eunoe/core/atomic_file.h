#pragma once
// Files that must never be seen half-written (checkpoints, .pvd collections): written
// to a temporary beside the target, flushed, then renamed over it (rename is atomic on
// POSIX file systems), so a crash leaves the previous version intact.

#include <string>

namespace eunoe::core
{
/// Writes @p content to @p path atomically. Throws std::runtime_error on failure.
void write_file_atomically(const std::string &path, const std::string &content);

/// Creates the directory @p path and its parents (like mkdir -p).
void create_directories(const std::string &path);
} // namespace eunoe::core
