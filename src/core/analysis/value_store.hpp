#pragma once
// Rows of doubles of a fixed width, kept in the order appended and read back in full passes: what
// the Monte Carlo summary keeps of each flown sample to compute its statistics exactly at the end.
// The core keeps them in memory; io/spill_value_store keeps all but a bounded buffer in a
// temporary file, so that a summary's memory does not grow with the number of samples.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace reentry::analysis {

class value_store {
 public:
  using visitor = std::function<void(std::span<const double> row)>;

  explicit value_store(std::size_t width) : m_width(width) {}
  virtual ~value_store() = default;
  value_store(const value_store&) = delete;
  value_store& operator=(const value_store&) = delete;

  [[nodiscard]] std::size_t width() const { return m_width; }
  [[nodiscard]] virtual std::size_t size() const = 0;  // rows
  // row.size() == width() (the caller's duty).
  virtual void append(std::span<const double> row) = 0;
  // visit(row) for every row, in the order appended.
  virtual void for_each(const visitor& visit) const = 0;

 private:
  std::size_t m_width;
};

class memory_value_store final : public value_store {
 public:
  using value_store::value_store;
  [[nodiscard]] std::size_t size() const override { return m_values.size() / width(); }
  void append(std::span<const double> row) override {
    m_values.insert(m_values.end(), row.begin(), row.end());
  }
  void for_each(const visitor& visit) const override {
    for (std::size_t i = 0; i < m_values.size(); i += width())
      visit(std::span<const double>(m_values).subspan(i, width()));
  }

 private:
  std::vector<double> m_values;
};

}  // namespace reentry::analysis
