#pragma once
// Bad input at the edge (files, configuration, command line) is a typed exception that the app
// turns into one clear message and a non-zero exit (STYLE.md, errors: one channel per kind).

#include <stdexcept>
#include <string>

namespace meander {

class InputError : public std::runtime_error {
 public:
  // file: the offending file (or "command line"); field: the key or element; what: the problem
  // including the allowed range where one exists.
  InputError(std::string file, std::string field, const std::string& problem)
      : std::runtime_error(Format(file, field, problem)),
        file_(std::move(file)),
        field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string Format(const std::string& file, const std::string& field,
                            const std::string& problem) {
    std::string s = file;
    if (!field.empty()) s += (s.empty() ? "" : ": ") + field;
    return s + (s.empty() ? "" : ": ") + problem;
  }
  std::string file_, field_;
};

}  // namespace meander
