// knudsen extract: values out of a knudsen JSON for make and gnuplot, which cannot read JSON:
// one value (--key /meta/C, printed) or columns of arrays (--columns /trace/t,/trace/x_cm --out F);
// with --rows /shooting the columns are fields of the objects of that array (--columns
// rtol,cpu_seconds, or pointers into them, dilute_n/value); booleans are written as 1 and 0.
#include <cstdio>
#include <sstream>

#include "analysis/run_data.h"
#include "common/command.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "common/params.h"

namespace knudsen {
namespace {

int run_extract_command(const Params& p, int, char**) {
  const std::string in = p.text("in");
  const nlohmann::json j = read_json_file(in, "input");
  require(p.has("key") != p.has("columns"), "key/columns", "exactly one of --key and --columns",
          "both or neither");
  if (p.has("key")) {
    const nlohmann::json v = value_at(j, p.text("key"), in);
    std::printf("%s\n", v.is_string() ? v.get<std::string>().c_str() : dump_json(v).c_str());
    return 0;
  }
  require(p.has("out"), "out", "a file name (with --columns)", "unset");
  std::vector<std::string> names;
  std::vector<nlohmann::json> cols;
  std::stringstream list(p.text("columns"));
  const nlohmann::json rows = p.has("rows") ? value_at(j, p.text("rows"), in) : nlohmann::json();
  for (std::string key; std::getline(list, key, ',');) {
    if (p.has("rows")) {
      nlohmann::json c = nlohmann::json::array();
      for (const auto& r : rows) c.push_back(value_at(r, "/" + key, in));
      cols.push_back(c);
    } else {
      cols.push_back(value_at(j, key, in));
    }
    if (!cols.back().is_array() || (!cols.empty() && cols.back().size() != cols.front().size()))
      throw UsageError(in + ": " + key + " is not an array as long as the first column");
    names.push_back(key);
  }
  std::string text = "# " + in + ":";
  for (const auto& n : names) text += " " + n;
  text += "\n";
  char b[40];
  for (std::size_t r = 0; r < cols.front().size(); ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const auto& v = cols[c][r];
      // Booleans as 1 and 0, for gnuplot's conditions.
      const double x = v.is_number() ? v.get<double>() : v.is_boolean() ? v.get<bool>() : NAN;
      std::snprintf(b, sizeof b, "%s%.12g", c ? " " : "", x);
      text += b;
    }
    text += "\n";
  }
  write_file_atomically(p.text("out"), text);
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "extract",
    "print a value or write columns of a knudsen JSON (for make, gnuplot)",
    {{"in", K::Text, nullptr, "a knudsen JSON output", {}, false, false},
     {"key", K::Text, nullptr, "JSON pointer of one value to print, e.g. /meta/C", {}, true, false},
     {"columns",
      K::Text,
      nullptr,
      "comma-separated JSON pointers of equally long arrays",
      {},
      true,
      false},
     {"rows",
      K::Text,
      nullptr,
      "JSON pointer of an array of objects; --columns then names their fields",
      {},
      true,
      false},
     {"out",
      K::Text,
      nullptr,
      "table file for --columns (whitespace separated, NaN for null)",
      {},
      true,
      false}},
    &run_extract_command};

}  // namespace
}  // namespace knudsen
