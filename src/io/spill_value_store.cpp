#include "io/spill_value_store.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace reentry::io {

namespace {

std::string temporary_directory() {
  const char* dir = std::getenv("TMPDIR");
  return dir != nullptr && *dir != '\0' ? dir : "/tmp";
}

// An anonymous read-write file: made with mkstemp and unlinked before it is used.
std::FILE* anonymous_file() {
  const std::string dir = temporary_directory();
  std::string name = dir + "/reentry-summary-XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    throw input_error(
        fmt::format("{}: cannot create a temporary file for the summary: {} "
                    "(set TMPDIR to a writable directory)",
                    dir, std::strerror(errno)));
  ::unlink(name.c_str());
  std::FILE* f = ::fdopen(fd, "w+b");
  if (f == nullptr) {
    ::close(fd);
    throw input_error(fmt::format("{}: cannot open a temporary file for the summary: {}", dir,
                                  std::strerror(errno)));
  }
  return f;
}

[[noreturn]] void fail(const char* what) {
  throw input_error(fmt::format("{}: the summary's temporary file: cannot {}: {}",
                                temporary_directory(), what, std::strerror(errno)));
}

}  // namespace

spill_value_store::spill_value_store(std::size_t width, std::size_t expected_rows,
                                     std::size_t buffer_rows)
    : value_store(width), m_buffer_rows(std::max<std::size_t>(1, buffer_rows)) {
  m_buffer.reserve(m_buffer_rows * width);
  if (expected_rows > m_buffer_rows)
    m_file = anonymous_file();
}

spill_value_store::~spill_value_store() {
  if (m_file != nullptr)
    std::fclose(m_file);
}

void spill_value_store::append(std::span<const double> row) {
  m_buffer.insert(m_buffer.end(), row.begin(), row.end());
  if (buffered_rows() == m_buffer_rows)
    spill();
}

void spill_value_store::spill() {
  if (m_file == nullptr)
    m_file = anonymous_file();
  if (std::fseek(m_file, 0, SEEK_END) != 0)
    fail("seek");
  if (std::fwrite(m_buffer.data(), sizeof(double), m_buffer.size(), m_file) != m_buffer.size())
    fail("write");
  m_spilled_rows += buffered_rows();
  m_buffer.clear();
}

void spill_value_store::for_each(const visitor& visit) const {
  const std::size_t w = width();
  if (m_file != nullptr) {
    if (std::fflush(m_file) != 0 || std::fseek(m_file, 0, SEEK_SET) != 0)
      fail("rewind");
    std::vector<double> block(m_buffer_rows * w);
    std::size_t left = m_spilled_rows;
    while (left > 0) {
      const std::size_t rows = std::min(left, m_buffer_rows);
      if (std::fread(block.data(), sizeof(double) * w, rows, m_file) != rows)
        fail("read");
      for (std::size_t i = 0; i < rows; ++i)
        visit(std::span<const double>(block).subspan(i * w, w));
      left -= rows;
    }
  }
  for (std::size_t i = 0; i < m_buffer.size(); i += w)
    visit(std::span<const double>(m_buffer).subspan(i, w));
}

}  // namespace reentry::io
