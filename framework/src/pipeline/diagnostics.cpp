#include "pipeline/diagnostics.hpp"

#include <algorithm>

namespace vp::engine {

std::string Diagnostic::format() const {
  std::string out = where.file.empty() ? std::string("<pipeline>") : where.file;
  if (where.line > 0) out += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  switch (severity) {
    case Severity::error: out += ": error: "; break;
    case Severity::warning: out += ": warning: "; break;
    case Severity::note: out += ": note: "; break;
  }
  if (!stage.empty()) out += "stage '" + stage + "': ";
  return out + message;
}

void Diagnostics::error(SourceLocation where, std::string stage, std::string message) {
  items_.push_back({Diagnostic::Severity::error, std::move(where), std::move(stage), std::move(message)});
}

void Diagnostics::warning(SourceLocation where, std::string stage, std::string message) {
  items_.push_back({Diagnostic::Severity::warning, std::move(where), std::move(stage), std::move(message)});
}

void Diagnostics::note(SourceLocation where, std::string stage, std::string message) {
  items_.push_back({Diagnostic::Severity::note, std::move(where), std::move(stage), std::move(message)});
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::error; }));
}

}  // namespace vp::engine
