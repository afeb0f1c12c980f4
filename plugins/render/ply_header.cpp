#include "ply_header.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace vp::render {

namespace {

bool is_scalar_type(const std::string& t) {
  static const std::set<std::string> kTypes = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                               "float", "double", "int8",    "uint8",  "int16", "uint16",
                                               "int32", "uint32", "float32", "float64"};
  return kTypes.count(t) != 0;
}

struct Element {
  std::string name;
  std::set<std::string> properties;
};

}  // namespace

std::string ply_header_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return "no 'ply' line: not a PLY file";
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") return "no 'ply' line: not a PLY file";
  std::error_code ec;
  const auto bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec) return "cannot tell the file's size";
  std::vector<Element> elements;
  bool format = false;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    const std::string where = "header line " + std::to_string(number) + ": ";
    if (word == "end_header") {
      if (!format) return where + "no format line before end_header";
      if (elements.empty()) return where + "no element";
      for (const Element& e : elements) {
        if (e.properties.empty()) return where + "element '" + e.name + "' has no property";
      }
      const Element& vertex = elements.front();
      if (vertex.name != "vertex" || !vertex.properties.count("x") || !vertex.properties.count("y") ||
          !vertex.properties.count("z")) {
        return where + "the first element is not a vertex with x, y and z";
      }
      return "";
    }
    if (word == "format") {
      std::string kind, version;
      words >> kind >> version;
      if (kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") {
        return where + "unknown format '" + kind + "'";
      }
      format = true;
    } else if (word == "element") {
      Element e;
      double count = -1;
      words >> e.name >> count;
      if (e.name.empty() || !words || count < 0) return where + "an element needs a name and a count";
      if (count > bytes) return where + "element '" + e.name + "' counts more entries than the file has bytes";
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) return where + "a property before any element";
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> name;
        if (!is_scalar_type(count_type) || !is_scalar_type(item_type)) return where + "a list of unknown types";
      } else {
        words >> name;
        if (!is_scalar_type(type)) return where + "unknown property type '" + type + "'";
      }
      if (name.empty()) return where + "a property without a name";
      elements.back().properties.insert(name);
    } else if (word != "comment" && word != "obj_info" && !word.empty()) {
      return where + "unknown keyword '" + word + "'";
    }
  }
  return "no end_header line";
}

}  // namespace vp::render
