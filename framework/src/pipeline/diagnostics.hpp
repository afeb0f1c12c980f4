#pragma once
// Errors and warnings about a pipeline, each pointing at a file, line and column and naming the
// stage at fault, printed as `file:line:col: error: stage 'id' (type): message`.
#include <string>
#include <vector>

namespace vp::engine {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown (for example a --set on the command line)
  int column = 0;  // 1-based
};

struct Diagnostic {
  enum class Severity { error, warning, note };
  Severity severity = Severity::error;
  SourceLocation where;
  std::string stage;  // "id (type)" or empty for pipeline-wide problems
  std::string message;

  std::string format() const;
};

class Diagnostics {
 public:
  void error(SourceLocation where, std::string stage, std::string message);
  void warning(SourceLocation where, std::string stage, std::string message);
  // What a run will need that `vpipe validate` was not given (a required variable's value).
  void note(SourceLocation where, std::string stage, std::string message);

  bool has_errors() const;
  std::size_t error_count() const;
  const std::vector<Diagnostic>& all() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace vp::engine
