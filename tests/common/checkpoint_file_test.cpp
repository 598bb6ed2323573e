// The checkpoint file's header: refusals of other versions, other parameters, damage.
#include "common/checkpoint_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "approx.h"
#include "common/error.h"
#include "common/output.h"
#include "common/state_io.h"

using namespace knudsen;

namespace {

std::string temp_path(const std::string& name) {
  return "/tmp/knudsen-test-" + std::to_string(::getpid()) + "-" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string read_refusal(const std::string& path, const std::string& params) {
  try {
    read_checkpoint(path, params);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A checkpoint is read back by the same binary with the same parameters",
          "[common][checkpoint]") {
  const std::string path = temp_path("ok.ckpt");
  const std::string payload("state\0with\0zeros", 16);
  write_checkpoint(path, "N=187 e=0.9", payload);
  CHECK(read_checkpoint(path, "N=187 e=0.9") == payload);
  std::remove(path.c_str());
}

TEST_CASE("A checkpoint that does not fit is refused with one line saying why",
          "[common][checkpoint]") {
  const std::string path = temp_path("bad.ckpt");
  write_checkpoint(path, "N=187 e=0.9", "payload");
  const std::string good = slurp(path);
  std::string msg;
  SECTION("other parameters") {
    msg = read_refusal(path, "N=187 e=0.99");
    CHECK(msg.find("other parameters") != std::string::npos);
  }
  SECTION("another version") {
    std::string other = good;
    const std::size_t at = other.find(version());
    REQUIRE(at != std::string::npos);
    other[at] = 'X';
    spit(path, other);
    msg = read_refusal(path, "N=187 e=0.9");
    CHECK(msg.find("written by knudsen") != std::string::npos);
  }
  SECTION("a damaged payload") {
    std::string other = good;
    other[other.size() - 12] ^= 1;
    spit(path, other);
    msg = read_refusal(path, "N=187 e=0.9");
    CHECK(msg.find("damaged") != std::string::npos);
  }
  SECTION("a truncated file, an empty file, no file, another file") {
    for (const std::string& bytes :
         {good.substr(0, good.size() / 2), std::string(), std::string("{\"N\": 1}")}) {
      spit(path, bytes);
      msg = read_refusal(path, "N=187 e=0.9");
      CAPTURE(bytes.size(), msg);
      CHECK(!msg.empty());
    }
    std::remove(path.c_str());
    msg = read_refusal(path, "N=187 e=0.9");
    CHECK(msg.find("cannot be read") != std::string::npos);
  }
  CAPTURE(msg);
  CHECK(!msg.empty());
  CHECK(msg.find('\n') == std::string::npos);
  std::remove(path.c_str());
}
