#include "cameras_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vp/error.hpp>
#include <vp/files.hpp>

namespace vp::io {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxCameraFileBytes = 64u
                                               << 20;  // a million cameras' lines are about 200 MB; 64 MiB is plenty
// Real files' rotations are rounded or were fitted loosely: LM-O's ground truth is off by up to
// 2e-3 in R·Rᵀ. A rotation within this is accepted, then replaced by the nearest one.
constexpr double kRotationTolerance = 1e-2;

[[noreturn]] void fail(const fs::path& file, int line, const std::string& message) {
  throw Error("camera file " + file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
}

// The rotation nearest to R in the Frobenius norm, U·Vᵀ of its SVD.
cv::Matx33d nearest_rotation(const cv::Matx33d& R) {
  cv::Mat w, u, vt;
  cv::SVD::compute(R, w, u, vt);
  return cv::Matx33d(cv::Mat(u * vt));
}

void check(const fs::path& file, int line, Camera& c, std::set<std::string>& seen) {
  if (const std::string problem = camera_problem(c); !problem.empty()) {
    fail(file, line, "view '" + c.view + "': " + problem);
  }
  c.R = nearest_rotation(c.R);
  if (!seen.insert(c.view).second) fail(file, line, "view '" + c.view + "' has a camera already");
}

// parent[key] as `count` numbers. (A missing key is checked before its mark is read: yaml-cpp
// throws its own exception for the mark of a node that is not there.)
std::vector<double> numbers(const YAML::Node& parent, const char* key, std::size_t count, const fs::path& file) {
  const YAML::Node node = parent[key];
  const int line = (node ? node : parent).Mark().line + 1;
  if (!node || !node.IsSequence() || node.size() != count) {
    fail(file, line, std::string(key) + " must be " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  try {
    for (const YAML::Node& n : node) out.push_back(n.as<double>());
  } catch (const YAML::Exception&) {
    fail(file, line, std::string(key) + " must be numbers");
  }
  return out;
}

cv::Matx33d matrix(const std::vector<double>& v) {
  cv::Matx33d m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = v[static_cast<std::size_t>(i)];
  return m;
}

YAML::Node load(const fs::path& file) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    fail(file, 0, "cannot be read");
  } catch (const YAML::Exception& e) {
    fail(file, e.mark.line + 1, e.msg);
  }
}

Cameras middlebury(const fs::path& file) {
  std::ifstream in(file);
  if (!in) fail(file, 0, "cannot be read");
  Cameras out;
  std::set<std::string> seen;
  std::string line;
  long expected = -1;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;  // a blank line
    if (expected < 0) {
      char* end = nullptr;
      expected = std::strtol(first.c_str(), &end, 10);
      if (*end != '\0' || expected <= 0)
        fail(file, number, "must start with the number of cameras, not '" + first + "'");
      continue;
    }
    std::vector<double> v;
    for (double x; fields >> x;) v.push_back(x);
    if (v.size() != 21 || !fields.eof()) {
      fail(file, number, "a camera line is 'image k11 .. k33 r11 .. r33 t1 t2 t3' (22 fields)");
    }
    Camera c;
    c.view = fs::path(first).stem().string();
    c.K = matrix({v.begin(), v.begin() + 9});
    c.R = matrix({v.begin() + 9, v.begin() + 18});
    c.t = {v[18], v[19], v[20]};
    check(file, number, c, seen);
    out.cameras.push_back(std::move(c));
  }
  if (expected < 0) fail(file, 0, "holds no camera");
  if (static_cast<long>(out.cameras.size()) != expected) {
    fail(file, number,
         "announces " + std::to_string(expected) + " cameras but holds " + std::to_string(out.cameras.size()));
  }
  return out;
}

// "000003" for frame id "3"; fails naming the line on an id that is not a number.
std::string frame_name(const std::string& id, const fs::path& file, int line) {
  long frame = -1;
  std::size_t used = 0;
  try {
    frame = std::stol(id, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != id.size() || frame < 0) fail(file, line, "frame id '" + id + "' is not a whole number");
  char name[32];
  std::snprintf(name, sizeof name, "%06ld", frame);
  return name;
}

void check_size(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(file, 0, "does not exist or is not a file");
  if (fs::file_size(file, ec) > kMaxCameraFileBytes || ec) {
    fail(file, 0, "is larger than any camera file (" + std::to_string(kMaxCameraFileBytes >> 20) + " MiB)");
  }
}

Cameras bop(const fs::path& file) {
  const YAML::Node root = load(file);
  if (!root.IsMap() || root.size() == 0) fail(file, root.Mark().line + 1, "must map frame ids to {cam_K, ...}");
  Cameras out;
  std::set<std::string> seen;
  for (const auto& frame : root) {
    const int line = frame.second.Mark().line + 1;
    Camera c;
    const std::string id = frame.first.as<std::string>();
    c.view = frame_name(id, file, line);
    if (!frame.second.IsMap() || !frame.second["cam_K"]) fail(file, line, "frame " + id + " has no cam_K");
    c.K = matrix(numbers(frame.second, "cam_K", 9, file));
    if (frame.second["cam_R_w2c"] || frame.second["cam_t_w2c"]) {
      c.R = matrix(numbers(frame.second, "cam_R_w2c", 9, file));
      const std::vector<double> t = numbers(frame.second, "cam_t_w2c", 3, file);
      c.t = {t[0], t[1], t[2]};
    }
    check(file, line, c, seen);
    out.cameras.push_back(std::move(c));
  }
  return out;
}

Cameras yaml(const fs::path& file) {
  const YAML::Node root = load(file);
  if (!root.IsMap() || !root["cameras"] || !root["cameras"].IsSequence() || root["cameras"].size() == 0) {
    fail(file, root.Mark().line + 1, "must hold `cameras:`, a list of {view, K: [9], R: [9], t: [3]}");
  }
  Cameras out;
  std::set<std::string> seen;
  for (const YAML::Node& node : root["cameras"]) {
    const int line = node.Mark().line + 1;
    if (!node.IsMap() || !node["view"] || !node["view"].IsScalar()) fail(file, line, "a camera needs its `view`");
    Camera c;
    c.view = node["view"].as<std::string>();
    c.K = matrix(numbers(node, "K", 9, file));
    c.R = matrix(numbers(node, "R", 9, file));
    const std::vector<double> t = numbers(node, "t", 3, file);
    c.t = {t[0], t[1], t[2]};
    check(file, line, c, seen);
    out.cameras.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::string camera_problem(const Camera& c) {
  const cv::Matx33d& K = c.K;
  for (int i = 0; i < 9; ++i) {
    if (!std::isfinite(K.val[i]) || !std::isfinite(c.R.val[i])) return "K and R must be finite numbers";
  }
  if (!std::isfinite(c.t[0]) || !std::isfinite(c.t[1]) || !std::isfinite(c.t[2])) return "t must be finite numbers";
  if (K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0) return "K is not upper triangular";
  if (!(K(0, 0) > 0) || !(K(1, 1) > 0)) return "K's focal lengths must be positive (K is singular or flipped)";
  if (std::abs(K(2, 2) - 1) > 1e-9) return "K's last entry must be 1";
  const cv::Matx33d error = c.R * c.R.t() - cv::Matx33d::eye();
  if (cv::norm(error, cv::NORM_INF) > kRotationTolerance) return "R is not orthonormal (R·Rᵀ is not I)";
  if (cv::determinant(c.R) < 0) return "R is a reflection (determinant −1), not a rotation";
  return {};
}

Cameras read_cameras(const fs::path& file, CameraFormat format) {
  check_size(file);
  if (format == CameraFormat::automatic) {
    const std::string ext = lowercase_extension(file);
    if (ext == ".json") {
      format = CameraFormat::bop;
    } else if (ext == ".yaml" || ext == ".yml") {
      format = CameraFormat::yaml;
    } else if (ext == ".txt") {
      format = CameraFormat::middlebury;
    } else {
      fail(file, 0, "is of no known camera format (Middlebury *_par.txt, BOP *.json, *.yaml); set `format`");
    }
  }
  Cameras out;
  try {
    out = format == CameraFormat::middlebury ? middlebury(file) : format == CameraFormat::bop ? bop(file) : yaml(file);
  } catch (const YAML::Exception& e) {  // a node of another shape than the checks expect
    fail(file, e.mark.line + 1, e.msg);
  }
  if (out.cameras.empty()) fail(file, 0, "holds no camera");
  out.source = file.string();
  return out;
}

namespace {

std::vector<ObjectPose> object_poses(const fs::path& file) {
  const YAML::Node root = load(file);
  if (!root.IsMap() || root.size() == 0) {
    fail(file, root.Mark().line + 1, "must map frame ids to lists of {cam_R_m2c, cam_t_m2c, obj_id}");
  }
  std::vector<ObjectPose> out;
  for (const auto& frame : root) {
    const int frame_line = frame.second.Mark().line + 1;
    const std::string view = frame_name(frame.first.as<std::string>(), file, frame_line);
    if (!frame.second.IsSequence()) fail(file, frame_line, "frame " + view + " must list its objects");
    for (const YAML::Node& node : frame.second) {
      const int line = node.Mark().line + 1;
      if (!node.IsMap() || !node["obj_id"]) fail(file, line, "frame " + view + ": an object needs its obj_id");
      ObjectPose pose;
      pose.view = view;
      try {
        pose.object = node["obj_id"].as<int>();
      } catch (const YAML::Exception&) {
        fail(file, line, "frame " + view + ": obj_id must be a whole number");
      }
      if (pose.object <= 0) fail(file, line, "frame " + view + ": obj_id must be positive");
      pose.R = matrix(numbers(node, "cam_R_m2c", 9, file));
      const std::vector<double> t = numbers(node, "cam_t_m2c", 3, file);
      pose.t = {t[0], t[1], t[2]};
      Camera as_camera;  // the pose must pass a camera's checks of R and t
      as_camera.R = pose.R;
      as_camera.t = pose.t;
      if (const std::string problem = camera_problem(as_camera); !problem.empty()) {
        fail(file, line, "frame " + view + ", object " + std::to_string(pose.object) + ": " + problem);
      }
      pose.R = nearest_rotation(pose.R);
      out.push_back(std::move(pose));
    }
  }
  return out;
}

}  // namespace

std::vector<ObjectPose> read_object_poses(const fs::path& file) {
  check_size(file);
  try {
    return object_poses(file);
  } catch (const YAML::Exception& e) {  // a node of another shape than the checks expect
    fail(file, e.mark.line + 1, e.msg);
  }
}

}  // namespace vp::io
