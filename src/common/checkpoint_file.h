#pragma once
// The checkpoint file: a header, then a run's state as StateWriter bytes, then a checksum.
//   "knudsen-checkpoint\n", format number, the writing binary's version (version()), a hash of
//   the parameters that determine the trajectory, the payload's length, the payload, and the
//   FNV-1a hash of the payload.
// A checkpoint is refused (UsageError, one line) when it was written by another version of the
// program (its trajectory could differ in the last bit), with other parameters, or when it is
// damaged; it is written atomically (write_file_atomically), so a kill never leaves half a file.
#include <cstdint>
#include <string>
#include <string_view>

namespace knudsen {

// FNV-1a, 64 bits.
std::uint64_t fnv1a(std::string_view bytes);
// A 64-bit hash as 16 hex digits (JSON numbers would lose the bits above 2^53 in many readers).
std::string hex64(std::uint64_t v);

// `params` is the canonical text of the parameters the state depends on; only its hash is stored.
void write_checkpoint(const std::string& path, const std::string& params,
                      const std::string& payload);
// The payload, after checking the header against this binary and `params`.
std::string read_checkpoint(const std::string& path, const std::string& params);

}  // namespace knudsen
