#pragma once
// What is in flight on one link (messages, in send order) or to one robot's motors
// (commands, in issue order). Latency is mostly well under a controller period, so there
// are rarely more than one or two at a time: those sit in the owner itself, so that
// sending and receiving touch one place in memory; a longer queue (a delay fault, a slow
// network) moves to the heap until it empties.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace formsim::engine {

template <typename T, std::size_t kInline>
class FlightQueue {
 public:
  std::size_t size() const { return onHeap_ ? heap_.size() : count_; }
  bool empty() const { return size() == 0; }
  const T* begin() const { return onHeap_ ? heap_.data() : fixed_.data(); }
  const T* end() const { return begin() + size(); }

  void push_back(const T& item) {
    if (!onHeap_ && count_ < kInline) {
      fixed_[count_++] = item;
      return;
    }
    if (!onHeap_) {
      heap_.assign(fixed_.begin(), fixed_.begin() + static_cast<std::ptrdiff_t>(count_));
      onHeap_ = true;
    }
    heap_.push_back(item);
  }
  /// Puts `item` before everything queued.
  void push_front(const T& item) {
    push_back(item);
    T* first = onHeap_ ? heap_.data() : fixed_.data();
    std::rotate(first, first + size() - 1, first + size());
  }
  void clear() {
    count_ = 0;
    heap_.clear();  // keeps its capacity for the next long queue
    onHeap_ = false;
  }
  /// Removes the first `count` items.
  void eraseFront(std::size_t count) {
    if (count >= size()) return clear();
    T* first = onHeap_ ? heap_.data() : fixed_.data();
    std::move(first + count, first + size(), first);
    if (onHeap_) {
      heap_.resize(heap_.size() - count);
    } else {
      count_ -= count;
    }
  }
  /// Removes the items `remove` selects; the others keep their order.
  template <typename Predicate>
  void eraseIf(Predicate remove) {
    if (onHeap_) {
      std::erase_if(heap_, remove);
      if (heap_.empty()) clear();
      return;
    }
    count_ = static_cast<std::size_t>(std::remove_if(fixed_.begin(), fixed_.begin() + static_cast<std::ptrdiff_t>(count_), remove) -
                                      fixed_.begin());
  }

 private:
  // The size first: it is what a look at an empty queue reads (and what a prefetch of
  // the queue's first cache line brings).
  std::size_t count_ = 0;
  bool onHeap_ = false;
  std::array<T, kInline> fixed_{};
  std::vector<T> heap_;
};

}  // namespace formsim::engine
