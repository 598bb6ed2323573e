#pragma once
// Binary streams of a simulation's state, for checkpoints: numbers are stored as their bytes
// (little-endian x86-64, the platform the bit-identical guarantee is made for), so a state read
// back is the same bits. The reader checks every length against what the caller expects and
// throws CorruptState instead of reading past the end.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace knudsen {

struct CorruptState : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  // An x87 long double (64-bit mantissa) as two doubles, exactly: the high 53 bits and the rest.
  void f80(long double v);
  void text(const std::string& s);
  void f64s(const std::vector<double>& v);
  void i64s(const std::vector<std::int64_t>& v);
  const std::string& bytes() const { return out_; }

 private:
  void raw(const void* p, std::size_t n) {
    if (n > 0) out_.append(static_cast<const char*>(p), n);
  }
  std::string out_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : in_(bytes) {}
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::int64_t i64() { return get<std::int64_t>(); }
  double f64() { return get<double>(); }
  long double f80();
  std::string text();
  // A vector whose length must be `expected` (or anything up to `max` when expected is npos).
  static constexpr std::size_t npos = ~std::size_t{0};
  std::vector<double> f64s(std::size_t expected, std::size_t max = npos);
  std::vector<std::int64_t> i64s(std::size_t expected, std::size_t max = npos);
  bool at_end() const { return pos_ == in_.size(); }

 private:
  template <class T>
  T get() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  void take(void* p, std::size_t n);
  std::size_t length(std::size_t expected, std::size_t max, std::size_t item);
  std::string_view in_;
  std::size_t pos_ = 0;
};

}  // namespace knudsen
