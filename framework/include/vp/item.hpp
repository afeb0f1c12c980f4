#pragma once
// An item is the unit the scheduler runs through the whole graph as one job: one image, or one
// set of views of an object (a part photographed by four cameras is one item).
#include <string>
#include <vector>

namespace vp {

struct View {
  std::string name;  // e.g. the file stem "chair_cam2"
  std::string path;  // where the source reads it from
};

struct ItemSpec {
  std::string key;  // unique within a run; names the item in results and output files
  std::vector<View> views;
};

}  // namespace vp
