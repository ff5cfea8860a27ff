#pragma once

#include <cstddef>
#include <vector>

namespace retrace::ui {

/// A fixed-capacity buffer that keeps the newest `capacity` items (oldest overwritten first).
template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : items_(capacity ? capacity : 1) {}

  void push(const T& item) {
    items_[(start_ + size_) % items_.size()] = item;
    if (size_ < items_.size()) {
      ++size_;
    } else {
      start_ = (start_ + 1) % items_.size();
    }
  }
  void clear() { start_ = size_ = 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return items_.size(); }
  bool empty() const { return size_ == 0; }
  /// i = 0 is the oldest item.
  const T& at(std::size_t i) const { return items_[(start_ + i) % items_.size()]; }
  const T& back() const { return at(size_ - 1); }

 private:
  std::vector<T> items_;
  std::size_t start_ = 0;
  std::size_t size_ = 0;
};

}  // namespace retrace::ui
