#pragma once
// Errors users see. Every message names the file (when there is one) and the problem, so the CLI
// can print it as is and exit non-zero (SPEC §8).
#include <stdexcept>
#include <string>

namespace dismantle {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem with an input file: message is "<file>: <problem>".
class InputError : public Error {
 public:
  InputError(const std::string& file, const std::string& problem)
      : Error(file + ": " + problem), file_(file), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string problem_;
};

// The user asked for work that was cancelled (Ctrl-C, Cancel button); previous results stay valid.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace dismantle
