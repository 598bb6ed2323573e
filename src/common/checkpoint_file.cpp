#include "common/checkpoint_file.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "common/error.h"
#include "common/output.h"
#include "common/state_io.h"

namespace knudsen {
namespace {
constexpr std::string_view kMagic = "knudsen-checkpoint\n";
// 2: replicas store their transient fingerprint; 3: and the CPU seconds spent so far; 4: and
// whether each has ended its run, and the recorder the state of the rods
constexpr std::uint64_t kFormat = 4;
}  // namespace

std::string hex64(std::uint64_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

void write_checkpoint(const std::string& path, const std::string& params,
                      const std::string& payload) {
  StateWriter w;
  w.u64(kFormat);
  w.text(version());
  w.u64(fnv1a(params));
  w.text(payload);
  w.u64(fnv1a(payload));
  write_file_atomically(path, std::string(kMagic) + w.bytes());
}

std::string read_checkpoint(const std::string& path, const std::string& params) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("checkpoint " + path + " cannot be read (missing or unreadable)");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string where = "checkpoint " + path + ": ";
  if (std::string_view(file).substr(0, kMagic.size()) != kMagic)
    throw UsageError(where + "not a knudsen checkpoint file");
  StateReader r(std::string_view(file).substr(kMagic.size()));
  try {
    const std::uint64_t format = r.u64();
    if (format != kFormat)
      throw UsageError(where + "format " + std::to_string(format) + ", this binary reads format " +
                       std::to_string(kFormat));
    const std::string written_by = r.text();
    if (written_by != version())
      throw UsageError(where + "written by knudsen " + written_by + ", this is knudsen " +
                       version() + "; a run can only be resumed by the binary that started it");
    const std::uint64_t hash = r.u64();
    if (hash != fnv1a(params))
      throw UsageError(where + "written with other parameters (hash " + hex64(hash) +
                       ", these give " + hex64(fnv1a(params)) +
                       "); resume with exactly the parameters of the run that wrote it");
    std::string payload = r.text();
    if (r.u64() != fnv1a(payload) || !r.at_end()) throw CorruptState("checksum mismatch");
    return payload;
  } catch (const CorruptState& e) {
    throw UsageError(where + "damaged (" + e.what() + ")");
  }
}

}  // namespace knudsen
