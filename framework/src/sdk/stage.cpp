// Out-of-line virtual members, so each SDK class has one home (its vtable and type_info live in
// libvpipe, shared by every plugin).
#include <vp/plugin.hpp>
#include <vp/stage.hpp>

namespace vp {

Context::~Context() = default;
Stage::~Stage() = default;
Source::~Source() = default;
void Stage::open(const Params&) {}
Sink::~Sink() = default;
void Sink::open(const Params&, const RunOptions&) {}
bool Sink::completed_items(std::vector<std::string>&) { return false; }
void Sink::close(bool) {}
Registrar::~Registrar() = default;

const char* to_string(ItemStatus status) {
  switch (status) {
    case ItemStatus::ok: return "ok";
    case ItemStatus::failed: return "error";
    case ItemStatus::resumed: return "ok";
  }
  return "?";
}

}  // namespace vp
