#pragma once
// Atomic file replacement (SPEC §8: never overwrite a good file with a bad one): the bytes go to
// a temporary file in the target's directory, are flushed to disk (fsync), and only then renamed
// over the target; the directory is synced so the rename survives a crash. On any failure the
// temporary file is removed, the target is left as it was, and Error names the file.
#include <string>
#include <string_view>

namespace dismantle::store {

void writeFileAtomically(const std::string& path, std::string_view bytes);

// The whole file, refusing files larger than maxBytes; InputError(path, ...) on failure.
std::string readWholeFile(const std::string& path, std::size_t maxBytes);

}  // namespace dismantle::store
