// The parameter dictionary: what is declared is read from the scene and the flags with a stated
// precedence, and anything else is an error; plus inputs the fuzzer found (tests/fuzz/) that once
// escaped as crashes.
#include "common/params.h"

#include <string>
#include <vector>

#include "approx.h"
#include "cli.h"
#include "commands/scene_specs.h"
#include "common/error.h"
#include "common/scene_keys.h"

using namespace knudsen;

namespace {

Params parse_with(const std::vector<ParamSpec>& specs, std::vector<std::string> args) {
  args.insert(args.begin(), {"knudsen", "md"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return Params::parse("md", specs, static_cast<int>(argv.size()), argv.data());
}

Params parse(std::vector<std::string> args) {
  static const std::vector<ParamSpec> specs = {{"out", ParamKind::Text, nullptr, "output file"}};
  return parse_with(specs, std::move(args));
}

// A command that reads N and e, with the scene commands' scene keys added as md's are.
const std::vector<ParamSpec>& md_like() {
  static const std::vector<ParamSpec> specs = with_foreign_scene_keys(
      {
          {"N", ParamKind::Integer, 187, "number of rods"},
          {"e", ParamKind::Real, nullptr, "coefficient of restitution"},
          {"out", ParamKind::Text, nullptr, "output file", {}, true, false},
      },
      commands::scene_commands());
  return specs;
}

}  // namespace

TEST_CASE(
    "Flags win over the scene file, the scene over the defaults, and each value says where it came "
    "from",
    "[common][params]") {
  const std::string scene =
      test::write_temp(test::scratch("precedence.json"), R"({"N": 20, "e": 0.9})");
  SECTION("a flag overrides the scene") {
    const Params p = parse_with(md_like(), {"--scene", scene, "--e", "0.99"});
    CHECK(p.real("e") == 0.99);
    CHECK(p.origin("e") == "flag --e");
    CHECK(p.integer("N") == 20);
    CHECK(p.origin("N") == "scene " + scene);
  }
  SECTION("a default is used only when neither gives a value") {
    const Params p = parse_with(md_like(), {"--e", "0.5"});
    CHECK(p.integer("N") == 187);
    CHECK(p.origin("N") == "default");
    CHECK_FALSE(p.has("out"));
  }
  SECTION("a parameter without a default must be given") {
    CHECK_THROWS_WITH(parse_with(md_like(), {"--N", "5"}),
                      Catch::Contains("parameter e is required"));
  }
  std::remove(scene.c_str());
}

TEST_CASE("A parameter no command reads is an error, in a scene file and as a flag",
          "[common][params]") {
  SECTION("a misspelled flag names itself and the known flags") {
    CHECK_THROWS_WITH(
        parse_with(md_like(), {"--e", "0.9", "--NN", "5"}),
        Catch::Contains("unknown flag --NN") && Catch::Contains("known: scene, N, e, out"));
  }
  SECTION("a misspelled scene key names itself") {
    const std::string scene =
        test::write_temp(test::scratch("misspelled.json"), R"({"e": 0.9, "T_0": 1})");
    CHECK_THROWS_WITH(parse_with(md_like(), {"--scene", scene}),
                      Catch::Contains("unknown key \"T_0\""));
    std::remove(scene.c_str());
  }
  SECTION(
      "another command's scene key is allowed in the scene, type-checked, but refused as a flag") {
    const std::string scene =
        test::write_temp(test::scratch("shared.json"), R"({"e": 0.9, "C": 812})");
    CHECK(parse_with(md_like(), {"--scene", scene}).real("e") == 0.9);
    CHECK_THROWS_WITH(parse_with(md_like(), {"--e", "0.9", "--C", "812"}),
                      Catch::Contains("flag --C is not a parameter of knudsen md"));
    const std::string wrong =
        test::write_temp(test::scratch("shared-wrong.json"), R"({"e": 0.9, "C": "big"})");
    CHECK_THROWS_WITH(parse_with(md_like(), {"--scene", wrong}), Catch::Contains("C"));
    std::remove(scene.c_str());
    std::remove(wrong.c_str());
  }
  SECTION("a flag-only parameter is refused in a scene file") {
    const std::string scene =
        test::write_temp(test::scratch("flag-only.json"), R"({"e": 0.9, "out": "x.json"})");
    CHECK_THROWS_WITH(parse_with(md_like(), {"--scene", scene}),
                      Catch::Contains("unknown key \"out\""));
    std::remove(scene.c_str());
  }
}

TEST_CASE("A value of the wrong kind is refused with the parameter's name and the allowed values",
          "[common][params]") {
  for (const std::string bad : {"1.5", "1e3", "many", "", "-0x10"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(parse_with(md_like(), {"--e", "0.9", "--N", bad}),
                      Catch::Contains("parameter N") && Catch::Contains("integer"));
  }
  for (const std::string bad : {"abc", "0.9x", "", "1,5"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(parse_with(md_like(), {"--e", bad}), Catch::Contains("parameter e"));
  }
}

TEST_CASE("An argument that is not UTF-8 is refused when parsed, not when the output is written",
          "[common][params]") {
  // The outputs record the arguments as JSON text, which cannot hold it.
  for (const std::string bad : {"a.jso\xee", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(parse({"--out", bad}), Catch::Contains("not valid UTF-8"));
  }
  CHECK(parse({"--out", "r\xc3\xa9sultat-\xe2\x82\xac-\xf0\x9f\x98\x80.json"})
            .to_json()
            .dump()
            .size() > 0);
}

TEST_CASE(
    "A scene number too large for the JSON parser is refused as bad JSON, not as an internal error",
    "[common][params]") {
  // Found by the fuzzer: nlohmann's parser reports it as out_of_range, not parse_error.
  const std::string scene =
      test::write_temp(test::scratch("overflow.json"), "{\"e\": 4955161E30049551}");
  CHECK_THROWS_AS(parse_with(md_like(), {"--scene", scene}), UsageError);
  CHECK_THROWS_WITH(parse_with(md_like(), {"--scene", scene}),
                    Catch::Contains("is not valid JSON"));
  std::remove(scene.c_str());
}

TEST_CASE("The usage text marks only parameters without a default as required",
          "[common][params]") {
  const std::vector<ParamSpec> specs = {
      {"quiet", ParamKind::Switch, nullptr, "no progress", {}, false, false},
      {"duration", ParamKind::Real, nullptr, "averaging time"},
      {"csv", ParamKind::Text, nullptr, "also write CSV", {}, true, false},
      {"N", ParamKind::Integer, 187, "number of rods"},
  };
  const std::string text = Params::usage("md", specs);
  INFO(text);
  // The line after each flag's own line holds its help and its default.
  auto help_of = [&](const std::string& flag) {
    const auto at = text.find("--" + flag + "\n") != std::string::npos
                        ? text.find("--" + flag + "\n")
                        : text.find("--" + flag + " ");
    REQUIRE(at != std::string::npos);
    const auto start = text.find('\n', at) + 1;
    return text.substr(start, text.find('\n', start) - start);
  };
  CHECK(help_of("quiet").find("[required]") == std::string::npos);
  CHECK(help_of("quiet").find("[default off]") != std::string::npos);
  CHECK(help_of("duration").find("[required]") != std::string::npos);
  CHECK(help_of("csv").find("[required]") == std::string::npos);
  CHECK(help_of("N").find("[default 187]") != std::string::npos);
  // A switch left out is off, not an error.
  const std::vector<std::string> args = {"knudsen", "md", "--duration", "1"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  CHECK_FALSE(Params::parse("md", specs, 4, argv.data()).on("quiet"));
}
