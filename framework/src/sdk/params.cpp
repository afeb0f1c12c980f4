#include <sstream>
#include <vp/params.hpp>

namespace vp {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::boolean: return "bool";
    case ParamType::integer: return "int";
    case ParamType::real: return "float";
    case ParamType::string: return "string";
  }
  return "?";
}

std::string to_string(const ParamValue& value) {
  struct Printer {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      std::ostringstream s;
      s << d;
      return s.str();
    }
    std::string operator()(const std::string& s) const { return '"' + s + '"'; }
  };
  return std::visit(Printer{}, value);
}

const char* to_string(PathKind kind) {
  switch (kind) {
    case PathKind::none: return "not a path";
    case PathKind::file: return "an existing file";
    case PathKind::folder: return "an existing folder";
    case PathKind::file_or_folder: return "an existing file or folder";
  }
  return "?";
}

}  // namespace vp
