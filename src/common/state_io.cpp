#include "common/state_io.h"

#include <cstring>
#include <limits>

namespace knudsen {

static_assert(std::numeric_limits<long double>::digits <= 106,
              "StateWriter::f80 stores a long double as two doubles");

void StateWriter::f80(long double v) {
  const double hi = static_cast<double>(v);
  f64(hi);
  f64(static_cast<double>(v - hi));
}

void StateWriter::text(const std::string& s) {
  u64(s.size());
  raw(s.data(), s.size());
}

void StateWriter::f64s(const std::vector<double>& v) {
  u64(v.size());
  raw(v.data(), v.size() * sizeof(double));
}

void StateWriter::i64s(const std::vector<std::int64_t>& v) {
  u64(v.size());
  raw(v.data(), v.size() * sizeof(std::int64_t));
}

void StateReader::take(void* p, std::size_t n) {
  if (n == 0) return;  // p may be the null data() of an empty vector
  if (n > in_.size() - pos_) throw CorruptState("the state ends early");
  std::memcpy(p, in_.data() + pos_, n);
  pos_ += n;
}

long double StateReader::f80() {
  const double hi = f64();
  return static_cast<long double>(hi) + f64();
}

std::size_t StateReader::length(std::size_t expected, std::size_t max, std::size_t item) {
  const std::uint64_t n = u64();
  if (expected != npos && n != expected)
    throw CorruptState("a stored length is " + std::to_string(n) + ", expected " +
                       std::to_string(expected));
  if ((max != npos && n > max) || n > (in_.size() - pos_) / item)
    throw CorruptState("a stored length is too large");
  return static_cast<std::size_t>(n);
}

std::string StateReader::text() {
  const std::size_t n = length(npos, npos, 1);
  std::string s(in_.substr(pos_, n));
  pos_ += n;
  return s;
}

std::vector<double> StateReader::f64s(std::size_t expected, std::size_t max) {
  std::vector<double> v(length(expected, max, sizeof(double)));
  take(v.data(), v.size() * sizeof(double));
  return v;
}

std::vector<std::int64_t> StateReader::i64s(std::size_t expected, std::size_t max) {
  std::vector<std::int64_t> v(length(expected, max, sizeof(std::int64_t)));
  take(v.data(), v.size() * sizeof(std::int64_t));
  return v;
}

}  // namespace knudsen
