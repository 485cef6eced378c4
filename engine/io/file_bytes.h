#pragma once
// Reading a whole input file with the checks every loader needs (exists, not a directory, not
// empty, not larger than the limit), so each message names the file and the problem.
#include <string>

#include "engine/io/load.h"

namespace dismantle {

std::string readFileBytes(const std::string& path, const LoadOptions& options);
// The same checks without reading; returns the size.
std::size_t checkInputFile(const std::string& path, const LoadOptions& options);

// True when the first bytes look like text (no NUL, few control characters). Used to refuse
// binary garbage given a text extension before a parser produces a confusing message.
bool looksLikeText(const std::string& bytes, std::size_t probe = 4096);

// The file name without folders and extension ("a/b/c.obj" -> "c").
std::string fileStem(const std::string& path);

}  // namespace dismantle
