// The parameter dictionary: inputs the fuzzer found (tests/fuzz/) that once escaped as crashes.
#include "common/params.h"

#include <string>
#include <vector>

#include "approx.h"
#include "common/error.h"

using namespace knudsen;

namespace {

Params parse(std::vector<std::string> args) {
  static const std::vector<ParamSpec> specs = {{"out", ParamKind::Text, nullptr, "output file"}};
  args.insert(args.begin(), {"knudsen", "md"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return Params::parse("md", specs, static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("An argument that is not UTF-8 is refused when parsed, not when the output is written",
          "[common][params]") {
  // The outputs record the arguments as JSON text, which cannot hold it.
  for (const std::string bad : {"a.jso\xee", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(parse({"--out", bad}), Catch::Contains("not valid UTF-8"));
  }
  CHECK(parse({"--out", "r\xc3\xa9sultat-\xe2\x82\xac-\xf0\x9f\x98\x80.json"}).to_json().dump().size() > 0);
}
