#include "common/params.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/json_file.h"

namespace knudsen {

namespace {

const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::Integer:
      return "an integer";
    case ParamKind::Real:
      return "a number";
    case ParamKind::Text:
      return "a string";
    case ParamKind::Choice:
      return "one of";
    case ParamKind::Switch:
      return "true or false";
  }
  return "";
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

// Outputs record every argument in JSON, which must be UTF-8: a file name that is not would make
// the output impossible to write at the end of a long run, so it is refused at the start.
bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80           ? 0
                      : (c >> 5) == 0x6  ? 1
                      : (c >> 4) == 0xE  ? 2
                      : (c >> 3) == 0x1E ? 3
                                         : -1;
    if (extra < 0 || s.size() - i <= static_cast<std::size_t>(extra)) return false;
    std::uint32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) {
      const unsigned char t = static_cast<unsigned char>(s[i + k]);
      if ((t >> 6) != 0x2) return false;
      cp = (cp << 6) | (t & 0x3F);
    }
    static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += extra + 1;
  }
  return true;
}

std::string allowed_text(const ParamSpec& s) {
  if (s.kind == ParamKind::Choice) return "one of " + join(s.choices, "|");
  return kind_name(s.kind);
}

// Converts a scene value or a flag's text to the declared kind, or throws.
nlohmann::json convert(const ParamSpec& s, const nlohmann::json& raw, const std::string& where) {
  auto fail = [&](const std::string& got) -> nlohmann::json {
    throw UsageError(where + ": parameter " + s.name + " must be " + allowed_text(s) + " (got " +
                     got + ")");
  };
  if (raw.is_string() && s.kind != ParamKind::Text && s.kind != ParamKind::Choice) {
    // A flag's text: parse it strictly, the whole string must be the number.
    const std::string t = raw.get<std::string>();
    if (s.kind == ParamKind::Switch) {
      if (t == "true" || t == "1") return true;
      if (t == "false" || t == "0") return false;
      return fail("'" + t + "'");
    }
    try {
      size_t used = 0;
      if (s.kind == ParamKind::Integer) {
        long long v = std::stoll(t, &used);
        if (used != t.size()) return fail("'" + t + "'");
        return v;
      }
      double v = std::stod(t, &used);
      if (used != t.size() || !std::isfinite(v)) return fail("'" + t + "'");
      return v;
    } catch (const std::logic_error&) {
      return fail("'" + t + "'");
    }
  }
  switch (s.kind) {
    case ParamKind::Integer:
      if (raw.is_number_integer()) return raw;
      if (raw.is_number_float()) {
        double v = raw.get<double>();
        if (std::floor(v) == v && std::fabs(v) < 9e15) return static_cast<long long>(v);
      }
      return fail(raw.dump());
    case ParamKind::Real:
      if (raw.is_number()) return raw.get<double>();
      return fail(raw.dump());
    case ParamKind::Switch:
      if (raw.is_boolean()) return raw;
      return fail(raw.dump());
    case ParamKind::Text:
      if (raw.is_string()) return raw;
      return fail(raw.dump());
    case ParamKind::Choice:
      if (raw.is_string()) {
        for (const auto& c : s.choices)
          if (c == raw.get<std::string>()) return raw;
      }
      return fail(raw.dump());
  }
  return fail(raw.dump());
}

}  // namespace

std::string Params::usage(const std::string& command, const std::vector<ParamSpec>& specs) {
  std::ostringstream os;
  os << "usage: knudsen " << command << " [--scene FILE.json] [options]\n";
  std::vector<std::string> foreign;
  for (const auto& s : specs) {
    if (s.foreign) {
      foreign.push_back(s.name);
      continue;
    }
    os << "  --" << s.name;
    if (s.kind != ParamKind::Switch)
      os << " " << (s.kind == ParamKind::Choice ? join(s.choices, "|") : "V");
    os << "\n      " << s.help;
    // A switch without a default is simply off unless given, never required.
    if (!s.default_value.is_null())
      os << " [default " << s.default_value.dump() << "]";
    else if (s.kind == ParamKind::Switch)
      os << " [default off]";
    else if (!s.optional)
      os << " [required]";
    if (!s.scene_key) os << " (flag only)";
    os << "\n";
  }
  if (!foreign.empty())
    os << "scene keys of the other commands, allowed in a scene file and not used here: "
       << join(foreign, ", ") << "\n";
  return os.str();
}

Params Params::parse(const std::string& command, const std::vector<ParamSpec>& specs, int argc,
                     char** argv, int first) {
  Params p;
  p.command_ = command;
  p.specs_ = specs;
  auto find = [&](const std::string& name) -> const ParamSpec* {
    for (const auto& s : p.specs_)
      if (s.name == name) return &s;
    return nullptr;
  };
  // What may be given as a flag (the command's own parameters) or as a scene key (own and
  // foreign scene keys).
  auto names = [&](bool scene) {
    std::vector<std::string> n;
    for (const auto& s : p.specs_)
      if (scene ? s.scene_key : !s.foreign) n.push_back(s.name);
    return join(n, ", ");
  };

  for (int i = 0; i < argc; ++i)
    if (!valid_utf8(argv[i]))
      throw UsageError("argument " + std::to_string(i) +
                       " is not valid UTF-8 (outputs record the arguments as JSON text)");

  // Pass 1: the flags, in order; --scene is remembered and read afterwards.
  nlohmann::json flags = nlohmann::json::object();
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") throw HelpRequested{usage(command, specs)};
    if (a.rfind("--", 0) != 0 || a.size() < 3)
      throw UsageError("unexpected argument '" + a + "' (flags are --name value; see knudsen " +
                       command + " --help)");
    std::string name = a.substr(2), val;
    bool inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      val = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    if (name == "scene") {
      if (!inline_value) {
        if (i + 1 >= argc) throw UsageError("flag --scene needs a file name");
        val = argv[++i];
      }
      p.scene_ = val;
      continue;
    }
    const ParamSpec* s = find(name);
    if (!s)
      throw UsageError("unknown flag --" + name + " for knudsen " + command + " (known: scene, " +
                       names(false) + ")");
    if (s->foreign)
      throw UsageError("flag --" + name + " is not a parameter of knudsen " + command + " (" +
                       s->help + "; in a scene file it is allowed)");
    if (s->kind == ParamKind::Switch && !inline_value) {
      flags[name] = true;
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argc)
        throw UsageError("flag --" + name + " needs a value (" + allowed_text(*s) + ")");
      val = argv[++i];
    }
    if (flags.contains(name)) throw UsageError("flag --" + name + " given twice");
    flags[name] = convert(*s, val, "flag --" + name);
  }

  // Pass 2: the scene file, then the flags on top of it, then the defaults.
  if (!p.scene_.empty()) {
    const nlohmann::json scene = read_json_file(p.scene_, "scene file", true);
    if (!scene.is_object())
      throw UsageError("scene file " + p.scene_ + " must hold a JSON object {\"key\": value, ...}");
    for (auto it = scene.begin(); it != scene.end(); ++it) {
      if (!it.key().empty() && it.key()[0] == '_') continue;  // "_comment" and the like
      const ParamSpec* s = find(it.key());
      if (!s || !s->scene_key)
        throw UsageError("scene file " + p.scene_ + ": unknown key \"" + it.key() +
                         "\" for knudsen " + command + " (known: " + names(true) + ")");
      p.values_[it.key()] = convert(*s, it.value(), "scene file " + p.scene_);
      p.origins_[it.key()] = "scene " + p.scene_;
    }
  }
  for (auto it = flags.begin(); it != flags.end(); ++it) {
    p.values_[it.key()] = it.value();
    p.origins_[it.key()] = "flag --" + it.key();
  }
  for (const auto& s : p.specs_) {
    if (p.values_.contains(s.name)) continue;
    if (!s.default_value.is_null()) {
      p.values_[s.name] = s.default_value;
      p.origins_[s.name] = "default";
    } else if (s.kind == ParamKind::Switch) {
      p.values_[s.name] = false;
      p.origins_[s.name] = "default";
    } else if (!s.optional) {
      throw UsageError("parameter " + s.name + " is required (" + s.help + "): give --" + s.name +
                       (s.scene_key ? " or the scene key \"" + s.name + "\"" : std::string()));
    }
  }
  return p;
}

const ParamSpec& Params::spec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return s;
  throw std::logic_error("knudsen " + command_ + " reads undeclared parameter " + name);
}

const nlohmann::json& Params::value(const std::string& name) const {
  spec(name);
  if (!values_.contains(name))
    throw std::logic_error("parameter " + name + " is unset; check has() first");
  return values_.at(name);
}

bool Params::has(const std::string& name) const {
  spec(name);
  return values_.contains(name);
}
long long Params::integer(const std::string& name) const {
  return value(name).get<long long>();
}
double Params::real(const std::string& name) const {
  return value(name).get<double>();
}
std::string Params::text(const std::string& name) const {
  return value(name).get<std::string>();
}
bool Params::on(const std::string& name) const {
  return value(name).get<bool>();
}

void Params::derive(const std::string& name, const nlohmann::json& value) {
  spec(name);
  if (values_.contains(name)) return;
  values_[name] = value;
  origins_[name] = "derived";
}

std::string Params::origin(const std::string& name) const {
  return origins_.contains(name) ? origins_.at(name).get<std::string>() : "unset";
}

nlohmann::json Params::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : specs_) j[s.name] = values_.contains(s.name) ? values_.at(s.name) : nullptr;
  if (!scene_.empty()) j["scene"] = scene_;
  return j;
}

}  // namespace knudsen
