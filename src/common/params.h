#pragma once
// The parameter dictionary shared by every command. A command declares its parameters (name,
// kind, default, help); values come from an optional scene file (--scene FILE.json) and from
// flags, flags winning. A key or flag that is not declared is an error, so a misspelled
// parameter can never be silently ignored. Every resolved value is written to the output.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace knudsen {

enum class ParamKind { Integer, Real, Text, Choice, Switch };

struct ParamSpec {
  std::string name;
  ParamKind kind;
  nlohmann::json default_value;  // null: no default (required unless `optional`)
  std::string help;
  std::vector<std::string> choices = {};  // for ParamKind::Choice
  bool optional = false;                  // may stay unset (e.g. --csv)
  bool scene_key = true;                  // false: flag only (e.g. --out, --quiet)
  // A scene key that another command reads (one scene drives md, hydro and hybrid): accepted and
  // type-checked in a scene file, refused as a flag, since on the command line it would be unused.
  bool foreign = false;
};

class Params {
 public:
  // Parses argv[first..argc) for `command`. Throws UsageError on any mistake; --help throws
  // HelpRequested carrying the usage text.
  static Params parse(const std::string& command, const std::vector<ParamSpec>& specs, int argc,
                      char** argv, int first = 2);

  bool has(const std::string& name) const;
  long long integer(const std::string& name) const;
  double real(const std::string& name) const;
  std::string text(const std::string& name) const;
  bool on(const std::string& name) const;  // a Switch
  // Gives an unset parameter the value the command derived for it (e.g. bin = d), so that the
  // output records what was used; origin "derived".
  void derive(const std::string& name, const nlohmann::json& value);
  // Every declared parameter with its resolved value (null when unset), plus the scene path.
  nlohmann::json to_json() const;
  // Where a value came from ("flag --e", "scene FILE", "default"), for error messages.
  std::string origin(const std::string& name) const;

  // The usage text of a command, generated from its specs.
  static std::string usage(const std::string& command, const std::vector<ParamSpec>& specs);

 private:
  const ParamSpec& spec(const std::string& name) const;
  const nlohmann::json& value(const std::string& name) const;

  std::string command_;
  std::vector<ParamSpec> specs_;
  nlohmann::json values_ = nlohmann::json::object();
  nlohmann::json origins_ = nlohmann::json::object();
  std::string scene_;
};

struct HelpRequested {
  std::string text;
};

}  // namespace knudsen
