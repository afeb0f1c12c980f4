// Example config:
//   source:
//     type: render.MeshFolder
//     params: {dir: "${input}", copies: 3}
//
// Lists the meshes of a folder (OBJ, PLY, STL; sorted by name) as the run's items and reads each
// one. With `copies: N` each mesh is N items, `<name>_<k>`, so that a renderer downstream, seeded
// by the item, shoots N different query sets of one part.
#include <algorithm>
#include <filesystem>

#include "stages.hpp"

namespace vp::render {

namespace fs = std::filesystem;

namespace {

class MeshFolder final : public Source {
 public:
  struct Settings {
    std::string dir;
    int copies = 1;
  };

  static void declare(Contract& c) {
    c.doc("Lists the meshes (.obj, .ply, .stl) of a folder, sorted by name, as the run's items and reads each one.");
    c.output<Mesh>("mesh", "The item's mesh");
    c.required_param("dir", &Settings::dir, "A folder of meshes, or one mesh file")
        .must_exist(PathKind::file_or_folder);
    c.param("copies", &Settings::copies, 1, "Items per mesh, named <mesh>_<k> when more than one").range(1, 100000);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  std::vector<ItemSpec> enumerate() override {
    std::error_code ec;
    std::vector<fs::path> files;
    if (fs::is_directory(s_.dir, ec)) {
      for (const fs::directory_entry& e : fs::directory_iterator(s_.dir, ec)) {
        if (e.is_regular_file(ec) && is_mesh_file(e.path().string())) files.push_back(e.path());
      }
    } else {
      files.push_back(s_.dir);
    }
    if (files.empty()) throw Error("no meshes (.obj, .ply, .stl) in '" + s_.dir + "'");
    std::sort(files.begin(), files.end());
    std::vector<ItemSpec> items;
    for (const fs::path& f : files) {
      for (int k = 0; k < s_.copies; ++k) {
        const std::string key = f.stem().string() + (s_.copies > 1 ? "_" + std::to_string(k) : "");
        items.push_back({key, {View{f.stem().string(), f.string()}}});
      }
    }
    return items;
  }

  void process(Context& ctx) override { ctx.out("mesh", read_mesh(ctx.item().views.at(0).path)); }

 private:
  Settings s_;
};

}  // namespace

void register_mesh_folder(Registrar& r) { r.source<MeshFolder>("render.MeshFolder"); }

}  // namespace vp::render
