#include "io/output_writer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "io/io_errors.hpp"
#include "io/standard_output.hpp"

namespace reentry::io {
namespace {

// Enough that a row-by-row writer makes one system call per 8 KiB, and as little as stdio's
// buffer, which streamed_file used before: a streamed file's temporary shows its first rows as
// soon as before, and a process killed outright loses no more of them.
constexpr std::size_t buffer_capacity = 8 * 1024;
// The part of the target's name kept in the temporary's name: with ".", "." and the 6-character
// suffix it stays within NAME_MAX (255) for any name.
constexpr std::size_t temporary_name_bytes = 200;
// Linux's own limit on symbolic links followed in one lookup (MAXSYMLINKS).
constexpr int max_link_hops = 40;

std::string shown(const std::string& path) {
  // A NUL cannot be printed as such; every other byte is the user's own.
  std::string out;
  for (const char c : path)
    out += c == '\0' ? std::string("\\0") : std::string(1, c);
  return out;
}

std::string join(const std::string& dir, const std::string& leaf) {
  return !dir.empty() && dir.back() == '/' ? dir + leaf : dir + "/" + leaf;
}

// "dir/name" -> {"dir", "name"}; "name" -> {".", "name"}; "/name" -> {"/", "name"}.
std::pair<std::string, std::string> split(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos)
    return {".", path};
  return {slash == 0 ? std::string("/") : path.substr(0, slash), path.substr(slash + 1)};
}

// Follows `path` while it is a symbolic link, as open() would: the result names what the link
// finally points to (which may not exist yet: a dangling link names the file to create).
std::string resolve_links(const std::string& path, const std::string& shown_path) {
  std::string target = path;
  for (int hop = 0; hop <= max_link_hops; ++hop) {
    struct stat st {};
    if (::lstat(target.c_str(), &st) != 0) {
      if (errno == ENOENT)
        return target;
      throw input_error(
          fmt::format("{}: cannot write the file: {}", shown_path, std::strerror(errno)));
    }
    if (!S_ISLNK(st.st_mode))
      return target;
    std::vector<char> link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
    const ssize_t n = ::readlink(target.c_str(), link.data(), link.size());
    if (n < 0 || static_cast<std::size_t>(n) >= link.size()) {
      throw input_error(fmt::format("{}: cannot read the symbolic link {}: {}", shown_path, target,
                                    std::strerror(n < 0 ? errno : ENAMETOOLONG)));
    }
    const std::string to(link.data(), static_cast<std::size_t>(n));
    target = to.front() == '/' ? to : join(split(target).first, to);
  }
  throw input_error(fmt::format("{}: cannot write the file: {}", shown_path, std::strerror(ELOOP)));
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode))
    return "a directory";
  if (S_ISBLK(mode))
    return "a block device";
  if (S_ISSOCK(mode))
    return "a socket";
  return "not a file that can be written";
}

}  // namespace

namespace detail {

std::string random_suffix() {
  static constexpr std::string_view letters =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  // One engine per thread: two writers never share (or race on) a generator state.
  thread_local std::mt19937_64 engine{(static_cast<std::uint64_t>(std::random_device{}()) << 32) ^
                                      std::random_device{}()};
  std::uniform_int_distribution<std::size_t> pick(0, letters.size() - 1);
  std::string out(6, ' ');
  for (char& c : out)
    c = letters[pick(engine)];
  return out;
}

temporary_file create_temporary(const std::string& dir, const std::string& name,
                                const std::function<std::string()>& next_suffix,
                                const std::string& shown_path) {
  const std::string stem = "." + name.substr(0, temporary_name_bytes) + ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string candidate = join(dir, stem + next_suffix());
    // O_EXCL: a name already taken (another writer's temporary, a planted file or symbolic
    // link) is never opened; O_NOFOLLOW says the same for a link. Mode 0666: the kernel applies
    // the umask (and a default ACL), as for any file the user creates.
    const int fd = ::open(candidate.c_str(),
                          O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY, 0666);
    if (fd >= 0)
      return {fd, candidate};
    const int error = errno;
    // In the words of check_output_folder (a report's folder, checked before the work).
    if (error == ENOENT) {
      throw input_error(fmt::format(
          "{}: cannot create the output file: the folder {} does not exist; make it first, or "
          "give another path",
          shown_path, dir));
    }
    // (A folder that cannot be reached was found by output_writer's stat of the target.)
    if (error == EACCES) {
      throw input_error(
          fmt::format("{}: cannot create the output file: the folder {} is not writable: {}",
                      shown_path, dir, std::strerror(error)));
    }
    if (error != EEXIST && error != EINTR) {
      throw input_error(fmt::format("{}: cannot create the output file (its temporary in {}): {}",
                                    shown_path, dir, std::strerror(error)));
    }
  }
  throw input_error(
      fmt::format("{}: cannot create the output file: 100 temporary names in {} were all taken",
                  shown_path, dir));
}

}  // namespace detail

output_writer::output_writer(std::string path) : m_path(std::move(path)) {
  if (m_path.find('\0') != std::string::npos)
    throw input_error(shown(m_path) + ": the path contains a NUL character");
  if (m_path.empty())
    throw usage_error("the output file name is empty");
  if (is_standard_output(m_path)) {
    m_kind = kind::standard_output;
    return;
  }

  struct stat st {};
  if (::stat(m_path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode)) {
      // A block device is refused although writing one in place is possible: a trajectory
      // written over a disk is always a mistyped --out, and it destroys the disk's contents.
      throw input_error(
          fmt::format("{}: is {}, not a file to write the output to", m_path, kind_of(st.st_mode)));
    }
    if (!S_ISREG(st.st_mode)) {
      // A FIFO or a character device: written in place, never created or truncated.
      const int fd = ::open(m_path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd < 0) {
        throw input_error(fmt::format("{}: cannot open the output for writing: {}", m_path,
                                      std::strerror(errno)));
      }
      struct stat opened {};
      if (::fstat(fd, &opened) == 0 && !S_ISREG(opened.st_mode)) {
        m_kind = kind::in_place;
        m_fd = fd;
        m_target = m_path;
        return;
      }
      // Replaced by a regular file between the two looks: write it as one, below.
      ::close(fd);
    }
  } else if (errno == EACCES) {
    // A folder on the way cannot be searched: check_output_folder's words for it.
    throw input_error(fmt::format("{}: cannot write the file: the folder {} cannot be reached: {}",
                                  m_path, split(m_path).first, std::strerror(errno)));
  } else if (errno != ENOENT) {
    throw input_error(fmt::format("{}: cannot write the file: {}", m_path, std::strerror(errno)));
  }

  m_kind = kind::temporary;
  m_target = resolve_links(m_path, m_path);
  const auto [dir, name] = split(m_target);
  if (name.empty() || name == "." || name == "..")
    throw input_error(m_path + ": names a directory, not a file to write the output to");
  struct stat existing {};
  const bool exists = ::lstat(m_target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);

  detail::temporary_file t = detail::create_temporary(dir, name, detail::random_suffix, m_path);
  m_fd = t.fd;
  m_temporary = std::move(t.path);
  if (exists) {
    if (existing.st_uid != ::geteuid() || existing.st_gid != ::getegid()) {
      // Keep the owner when allowed (root rewriting a user's file). When not allowed the new file
      // is the writer's own, as with any editor that saves through a rename; not an error.
      const int kept = ::fchown(m_fd, existing.st_uid, existing.st_gid);
      static_cast<void>(kept);
    }
    // The permission bits stay the target's: a private file stays private.
    if (::fchmod(m_fd, existing.st_mode & 01777) != 0) {
      const int error = errno;
      abandon();
      throw input_error(fmt::format("{}: cannot give the new file the mode of the old one: {}",
                                    m_path, std::strerror(error)));
    }
  }
}

output_writer::~output_writer() {
  if (!m_committed)
    abandon();
}

void output_writer::write(std::string_view text) {
  if (!m_failure.empty())
    throw output_error(m_failure);
  if (m_committed)
    throw std::logic_error(m_path + ": written after it was completed");
  if (m_kind == kind::standard_output) {
    try {
      write_standard_output(text);
    } catch (const output_error& e) {
      m_failure = e.what();
      throw;
    }
    return;
  }
  if (m_buffer.size() + text.size() <= buffer_capacity) {
    m_buffer.append(text);
    return;
  }
  write_out(m_buffer);
  m_buffer.clear();
  if (text.size() >= buffer_capacity)
    write_out(text);
  else
    m_buffer.append(text);
}

void output_writer::commit() {
  if (m_committed)
    return;
  if (!m_failure.empty())
    throw output_error(m_failure);
  if (m_kind == kind::standard_output) {
    try {
      flush_standard_output();
    } catch (const output_error& e) {
      m_failure = e.what();
      throw;
    }
    m_committed = true;
    return;
  }
  write_out(m_buffer);
  m_buffer.clear();
  // fsync before the rename: without it a crash soon after can leave the new name on an empty
  // or short file (ext4's delayed allocation); the rename is meant to make that impossible.
  // EINVAL: a file system that cannot sync has nothing to wait for.
  if (m_kind == kind::temporary && ::fsync(m_fd) != 0 && errno != EINVAL)
    fail("cannot write", errno);
  const int closed = ::close(m_fd);
  m_fd = -1;
  // EINTR: Linux has closed the descriptor anyway, and any write error came with fsync above.
  if (closed != 0 && errno != EINTR)
    fail("cannot write", errno);
  if (m_kind == kind::temporary) {
    if (::rename(m_temporary.c_str(), m_target.c_str()) != 0)
      fail("cannot move the finished file into place", errno);
    m_temporary.clear();
  }
  m_committed = true;
}

void output_writer::write_out(std::string_view text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(m_fd, p, left);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      fail("cannot write", errno);
    }
    if (n == 0)
      fail("cannot write", EIO);  // no progress and no reason: never loop on it
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void output_writer::fail(const std::string& what, int error) {
  m_failure = fmt::format("{}: {}: {}", m_path, what, std::strerror(error));
  abandon();
  throw output_error(m_failure);
}

void output_writer::abandon() noexcept {
  if (m_fd >= 0) {
    ::close(m_fd);
    m_fd = -1;
  }
  if (!m_temporary.empty()) {
    ::unlink(m_temporary.c_str());
    m_temporary.clear();
  }
  m_buffer.clear();
}

}  // namespace reentry::io
