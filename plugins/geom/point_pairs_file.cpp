#include "point_pairs_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vp/error.hpp>

namespace vp::geom {

namespace {
constexpr std::uintmax_t kMaxBytes = 256u << 20;  // ten million pairs' lines
}

PointPairs read_point_pairs(const std::filesystem::path& file) {
  auto fail = [&](int line, const std::string& message) {
    throw Error("point-pair file " + file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(0, "does not exist or is not a file");
  if (std::filesystem::file_size(file, ec) > kMaxBytes || ec) {
    fail(0, "is larger than any point-pair file (" + std::to_string(kMaxBytes >> 20) + " MiB)");
  }
  std::ifstream in(file);
  if (!in) fail(0, "cannot be read");
  PointPairs out;
  out.source = file.string();
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first) || first[0] == '#') continue;
    fields.clear();
    fields.seekg(0);
    double v[6];
    int n = 0;
    while (n < 6 && fields >> v[n]) ++n;
    std::string rest;
    if (n != 6 || (fields.clear(), fields >> rest)) fail(number, "a pair is six numbers, 'x y z X Y Z'");
    for (double x : v) {
      if (!std::isfinite(x)) fail(number, "a pair's numbers must be finite");
    }
    out.model.emplace_back(v[0], v[1], v[2]);
    out.world.emplace_back(v[3], v[4], v[5]);
  }
  if (out.model.empty()) fail(0, "holds no point pair");
  return out;
}

}  // namespace vp::geom
