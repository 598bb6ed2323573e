#pragma once
// A long double running sum whose terms are added later, in the order given: the result has the
// bits of adding each term at once, but the event loop stores a double instead of loading,
// adding and storing an 80-bit value (slow x87 memory operations, and a chain through memory
// from one event to the next).
#include <cstddef>

namespace knudsen::engine {

class DeferredSum {
 public:
  explicit DeferredSum(long double& total) : total_(total) {}
  DeferredSum(const DeferredSum&) = delete;
  DeferredSum& operator=(const DeferredSum&) = delete;
  ~DeferredSum() { flush(); }

  [[gnu::always_inline]] void add(double x) {
    pending_[count_++] = x;
    if (count_ == kTerms) flush();
  }
  // Adds the pending terms to the total; call it before the total is read.
  void flush() {
    long double s = total_;
    for (std::size_t i = 0; i < count_; ++i) s += pending_[i];
    total_ = s;
    count_ = 0;
  }

 private:
  static constexpr std::size_t kTerms = 64;
  long double& total_;
  std::size_t count_ = 0;
  double pending_[kTerms];
};

}  // namespace knudsen::engine
