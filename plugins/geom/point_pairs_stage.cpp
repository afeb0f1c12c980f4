// Example config:
//   - id: pairs
//     type: geom.PointPairsFile
//     params: {path: "${input}/{item}.pairs.txt"}   # {item}: the item's name
//
// An item's 3D–3D correspondences from a text file (point_pairs_file.hpp): the same file for
// every item, or one per item when the path holds {item}.
#include "point_pairs_file.hpp"
#include "stages.hpp"

namespace vp::geom {

namespace {

class PointPairsFile final : public Stage {
 public:
  struct Settings {
    std::string path;
  };

  static void declare(Contract& c) {
    c.doc(
        "Reads 3D-3D correspondences, one pair per line 'x y z X Y Z' (a model-frame point, then its world "
        "position); {item} in the path is replaced by the item's name.");
    c.output<PointPairs>("pairs", "The model points and their world positions");
    c.required_param("path", &Settings::path, "The file; {item} in it is the item's name");
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    std::string path = s_.path;
    const std::string& key = ctx.item().key;
    for (std::size_t at = path.find("{item}"); at != std::string::npos; at = path.find("{item}", at + key.size())) {
      path.replace(at, 6, key);
    }
    ctx.out("pairs", read_point_pairs(path));
  }

 private:
  Settings s_;
};

}  // namespace

void register_point_pairs_file(Registrar& r) { r.stage<PointPairsFile>("geom.PointPairsFile"); }

}  // namespace vp::geom
