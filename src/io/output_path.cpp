#include "io/output_path.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "io/io_errors.hpp"
#include "io/standard_output.hpp"

namespace reentry::io {

void check_output_path(const std::string& path, std::string_view option_name) {
  if (path.empty()) {
    throw usage_error(fmt::format(
        "{}: the file name is empty; give a path, or - for standard output", option_name));
  }
  if (path.find('\0') != std::string::npos)
    throw usage_error(fmt::format("{}: the file name contains a NUL character", option_name));
}

void check_output_folder(const std::string& path, std::string_view option_name) {
  if (path.empty() || is_standard_output(path) || path.find('\0') != std::string::npos)
    return;
  if (path.back() == '/')
    throw input_error(fmt::format("{} {} ends in /; give a file name", option_name, path));
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      throw input_error(
          fmt::format("{} {} is a folder; give a file name in it", option_name, path));
    }
    // A FIFO or a device is written directly, not through a temporary in its folder.
    if (!S_ISREG(st.st_mode))
      return;
  }
  const std::string parent = std::filesystem::path(path).parent_path().string();
  const std::string folder = parent.empty() ? "." : parent;
  if (::stat(folder.c_str(), &st) != 0) {
    const int error = errno;
    if (error == ENOENT) {
      throw input_error(
          fmt::format("{} {}: the folder {} does not exist; make it first, or give another path",
                      option_name, path, folder));
    }
    throw input_error(fmt::format("{} {}: the folder {} cannot be reached: {}", option_name, path,
                                  folder, std::strerror(error)));
  }
  if (!S_ISDIR(st.st_mode)) {
    throw input_error(
        fmt::format("{} {}: {} is not a folder; give another path", option_name, path, folder));
  }
  // (Root may write anywhere access() says it can; a read-only file system still fails at the
  // end, saying why.)
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw input_error(fmt::format("{} {}: the folder {} is not writable: {}", option_name, path,
                                  folder, std::strerror(errno)));
  }
}

void input_files::add(const std::string& path, std::string_view what) {
  struct stat st {};
  // A NUL would make stat look at a shorter, different name.
  if (path.find('\0') != std::string::npos || ::stat(path.c_str(), &st) != 0)
    return;
  m_files.push_back({.device = static_cast<std::uintmax_t>(st.st_dev),
                     .inode = static_cast<std::uintmax_t>(st.st_ino),
                     .path = path,
                     .what = std::string(what)});
}

void refuse_if_input(const std::string& output_path, std::string_view option_name,
                     const input_files& inputs) {
  if (is_standard_output(output_path) || output_path.find('\0') != std::string::npos)
    return;
  struct stat st {};
  if (::stat(output_path.c_str(), &st) != 0)
    return;  // not there yet (or not reachable: writing it will say why)
  for (const input_files::file& f : inputs.files()) {
    if (f.device == static_cast<std::uintmax_t>(st.st_dev) &&
        f.inode == static_cast<std::uintmax_t>(st.st_ino)) {
      throw input_error(fmt::format("{} {} is {} {}: refusing to overwrite an input", option_name,
                                    output_path, f.what, f.path));
    }
  }
}

}  // namespace reentry::io
