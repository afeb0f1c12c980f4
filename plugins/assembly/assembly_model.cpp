#include "assembly_model.hpp"

#include <vtkMatrix4x4.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vp/error.hpp>

#include "contacts.hpp"

namespace vp::assembly {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxFileBytes = 16u << 20;  // thousands of parts are a few hundred kB

[[noreturn]] void fail(const fs::path& file, int line, const std::string& message) {
  throw Error("assembly file " + file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
}

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

// R (row-major, 9 numbers) and t (3) of a {R, t} map, either of which may be left out.
Eigen::Matrix4d pose_of(const YAML::Node& node, const fs::path& file, const std::string& what) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  auto numbers = [&](const char* key, std::size_t count) {
    std::vector<double> v;
    const YAML::Node n = node[key];
    if (!n) return v;
    if (!n.IsSequence() || n.size() != count) {
      fail(file, line_of(n), what + ": " + key + " must be " + std::to_string(count) + " numbers");
    }
    try {
      for (const YAML::Node& x : n) v.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      fail(file, line_of(n), what + ": " + key + " must be numbers");
    }
    for (double x : v) {
      if (!std::isfinite(x)) fail(file, line_of(n), what + ": " + key + " must be finite");
    }
    return v;
  };
  if (const std::vector<double> R = numbers("R", 9); !R.empty()) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = R[static_cast<std::size_t>(i)];
    if ((m * m.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-2 || m.determinant() < 0) {
      fail(file, line_of(node["R"]), what + ": R is not a rotation (orthonormal, determinant +1)");
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    T.topLeftCorner<3, 3>() = svd.matrixU() * svd.matrixV().transpose();
  }
  if (const std::vector<double> t = numbers("t", 3); !t.empty()) T.topRightCorner<3, 1>() << t[0], t[1], t[2];
  return T;
}

render::Mesh placed(const render::Mesh& mesh, const Eigen::Matrix4d& T) {
  if (T.isIdentity()) return mesh;
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, T(r, c));
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->SetMatrix(matrix);
  auto filter = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  filter->SetInputData(mesh.triangles);
  filter->SetTransform(transform);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return render::prepare_mesh(out, mesh.name);
}

std::string text_of(const YAML::Node& node, const char* key, const fs::path& file, const std::string& what) {
  const YAML::Node n = node[key];
  if (!n || !n.IsScalar() || n.Scalar().empty()) fail(file, line_of(node), what + " needs its `" + key + "`");
  return n.Scalar();
}

AssemblyGraph graph_of(const std::vector<std::string>& names, const fs::path& file, int line) {
  try {
    return AssemblyGraph(names);
  } catch (const Error& e) {
    fail(file, line, e.what());
  }
}

AssemblyModel parse_assembly(const YAML::Node& root, const fs::path& file) {
  if (!root.IsMap() || !root["parts"] || !root["parts"].IsSequence() || root["parts"].size() == 0) {
    fail(file, root.IsDefined() ? line_of(root) : 0, "must hold `parts:`, a list of {name, mesh}");
  }
  if (root["pose"] && !root["pose"].IsMap()) fail(file, line_of(root["pose"]), "pose is a map {R: [9], t: [3]}");
  const Eigen::Matrix4d world = root["pose"] ? pose_of(root["pose"], file, "pose") : Eigen::Matrix4d::Identity();
  std::vector<Part> parts;
  std::vector<std::string> names;
  for (const YAML::Node& node : root["parts"]) {
    if (!node.IsMap()) fail(file, line_of(node), "a part is a map {name, mesh, R, t}");
    Part part;
    part.name = text_of(node, "name", file, "a part");
    part.mesh_file = text_of(node, "mesh", file, "part '" + part.name + "'");
    const fs::path mesh_path =
        fs::path(part.mesh_file).is_absolute() ? fs::path(part.mesh_file) : file.parent_path() / part.mesh_file;
    try {
      part.mesh =
          placed(render::read_mesh(mesh_path.string()), world * pose_of(node, file, "part '" + part.name + "'"));
    } catch (const Error& e) {
      fail(file, line_of(node), "part '" + part.name + "': " + e.what());
    }
    part.mesh.name = part.name;
    names.push_back(part.name);
    parts.push_back(std::move(part));
  }
  AssemblyModel model{file.string(), std::move(parts), graph_of(names, file, line_of(root["parts"]))};
  model.world_from_assembly = world;
  if (const YAML::Node contacts = root["contacts"]) {
    if (!contacts.IsSequence()) fail(file, line_of(contacts), "contacts is a list of [part, part] pairs");
    for (const YAML::Node& pair : contacts) {
      if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
        fail(file, line_of(pair), "a contact is a pair of part names, [a, b]");
      }
      const int a = model.graph.find(pair[0].Scalar()), b = model.graph.find(pair[1].Scalar());
      for (const auto& [index, name] : {std::pair{a, pair[0].Scalar()}, std::pair{b, pair[1].Scalar()}}) {
        if (index < 0) fail(file, line_of(pair), "a contact names part '" + name + "', which the file does not list");
      }
      if (a == b) fail(file, line_of(pair), "part '" + pair[0].Scalar() + "' cannot touch itself");
      model.graph.connect(a, b);
    }
  } else if (const YAML::Node eps = root["contact_epsilon"]) {
    try {
      model.contact_epsilon = eps.as<double>();
    } catch (const YAML::Exception&) {
      fail(file, line_of(eps), "contact_epsilon must be a number");
    }
    if (!(model.contact_epsilon > 0) || !std::isfinite(model.contact_epsilon)) {
      fail(file, line_of(eps), "contact_epsilon must be a positive distance (world units)");
    }
    std::vector<const render::Mesh*> meshes;
    for (const Part& p : model.parts) meshes.push_back(&p.mesh);
    for (const auto& [a, b] : find_contacts(meshes, model.contact_epsilon)) model.graph.connect(a, b);
  } else {
    fail(file, line_of(root), "needs `contacts:` (pairs of part names) or `contact_epsilon:` to find them");
  }
  return model;
}

}  // namespace

AssemblyModel read_assembly(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(file, 0, "does not exist or is not a file");
  if (fs::file_size(file, ec) > kMaxFileBytes || ec) {
    fail(file, 0, "is larger than any assembly file (" + std::to_string(kMaxFileBytes >> 20) + " MiB)");
  }
  try {
    return parse_assembly(YAML::LoadFile(file.string()), file);
  } catch (const YAML::Exception& e) {  // a node of another shape than the checks above expect
    fail(file, e.mark.line + 1, e.msg);
  }
}

Camera seeing_posed(const Camera& camera, const AssemblyModel& model, const RigidPose& pose) {
  Eigen::Matrix4d item = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) item(r, c) = pose.R(r, c);
    item(r, 3) = pose.t[r];
  }
  const Eigen::Matrix4d m = item * model.world_from_assembly.inverse();
  Camera out = camera;
  const cv::Matx33d R(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
  out.t = camera.R * cv::Vec3d(m(0, 3), m(1, 3), m(2, 3)) + camera.t;
  out.R = camera.R * R;
  return out;
}

voxel::Box AssemblyModel::box() const {
  voxel::Box b{cv::Vec3d::all(std::numeric_limits<double>::max()), cv::Vec3d::all(-std::numeric_limits<double>::max())};
  for (const Part& p : parts) {
    double bounds[6];
    p.mesh.triangles->GetBounds(bounds);
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], bounds[2 * i]);
      b.hi[i] = std::max(b.hi[i], bounds[2 * i + 1]);
    }
  }
  return b;
}

}  // namespace vp::assembly
