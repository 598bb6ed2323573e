#pragma once
// A list of numbers given as one parameter, "0,500,1e4" (e.g. md --snapshot-at).
#include <string>
#include <vector>

namespace knudsen {

// The numbers of a comma-separated list, in the order given. Throws UsageError("parameter NAME
// must be ALLOWED (got ...)") naming the first item that is not a finite number, and for an
// empty list or an empty item.
std::vector<double> parse_number_list(const std::string& text, const std::string& name,
                                      const std::string& allowed);

}  // namespace knudsen
