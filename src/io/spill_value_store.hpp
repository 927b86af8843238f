#pragma once
// A value_store whose memory does not grow with its size: rows are gathered in a buffer of a fixed
// number of rows and each full buffer is appended to an anonymous temporary file (created in
// $TMPDIR, else /tmp, and unlinked at once, so nothing is left behind even after a crash).
// A Monte Carlo summary streams its samples' values here; 10^7 samples take 560 MB of disk and
// a few hundred kilobytes of memory.
#include <cstdio>
#include <vector>

#include "core/analysis/value_store.hpp"

namespace reentry::io {

class spill_value_store final : public analysis::value_store {
 public:
  // Throws input_error naming the directory when no temporary file can be made there: here,
  // when more rows than the buffer holds are expected (so a long run fails before it starts),
  // else once the buffer first fills. A run within the buffer never touches the disk.
  explicit spill_value_store(std::size_t width, std::size_t expected_rows = 0,
                             std::size_t buffer_rows = 4096);
  ~spill_value_store() override;

  [[nodiscard]] std::size_t size() const override { return m_spilled_rows + buffered_rows(); }
  void append(std::span<const double> row) override;
  void for_each(const visitor& visit) const override;

  [[nodiscard]] std::size_t spilled_rows() const { return m_spilled_rows; }
  // The doubles held in memory: at most 2 x buffer_rows x width (the buffer, and a read buffer
  // while for_each runs), whatever size() is.
  [[nodiscard]] std::size_t buffer_capacity() const { return m_buffer.capacity(); }

 private:
  [[nodiscard]] std::size_t buffered_rows() const { return m_buffer.size() / width(); }
  void spill();

  std::size_t m_buffer_rows;
  std::vector<double> m_buffer;
  std::size_t m_spilled_rows = 0;
  std::FILE* m_file = nullptr;
};

}  // namespace reentry::io
