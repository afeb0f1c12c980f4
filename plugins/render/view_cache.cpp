#include "view_cache.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <type_traits>
#include <vp/files.hpp>

namespace vp::render {

namespace {

constexpr char kMagic[8] = {'V', 'P', 'V', 'I', 'E', 'W', 'S', '1'};
constexpr std::uint32_t kMaxCount = 1u << 24;  // more of anything than a sane cache holds: malformed

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put(const std::string& text) {
    put(static_cast<std::uint32_t>(text.size()));
    bytes_ += text;
  }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what Writer wrote; any read past the end, or a count beyond reason, marks it failed.
class Reader {
 public:
  explicit Reader(std::string bytes) : bytes_(std::move(bytes)) {}
  template <class T>
  T get() {
    T value{};
    if (!ok_ || bytes_.size() - at_ < sizeof(T)) {
      ok_ = false;
      return value;
    }
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string text() {
    const auto n = count();
    if (!ok_ || bytes_.size() - at_ < n) {
      ok_ = false;
      return {};
    }
    std::string out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }
  std::uint32_t count() {
    const auto n = get<std::uint32_t>();
    if (n > kMaxCount || n > bytes_.size() - at_) ok_ = false;  // every element takes at least one byte
    return ok_ ? n : 0;
  }
  float finite() {
    const auto v = get<float>();
    if (!std::isfinite(v)) ok_ = false;
    return v;
  }
  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] bool at_end() const { return at_ == bytes_.size(); }

 private:
  std::string bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace

std::string view_cache_key(const std::string& mesh_bytes, const std::string& fingerprint) {
  std::ostringstream out;
  out << "mesh " << std::hex << std::setw(16) << std::setfill('0') << fnv1a(mesh_bytes) << std::dec << " bytes "
      << mesh_bytes.size() << "; " << fingerprint;
  return out.str();
}

std::filesystem::path view_cache_file(const std::filesystem::path& dir, const std::filesystem::path& mesh,
                                      const std::string& key) {
  std::ostringstream name;
  name << mesh.stem().string() << '-' << std::hex << std::setw(16) << std::setfill('0') << fnv1a(key) << ".views";
  return dir / name.str();
}

std::filesystem::path default_view_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::filesystem::path(xdg) / "vpipe/view_spheres";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".cache/vpipe/view_spheres";
  }
  return {};
}

void write_view_cache(const std::filesystem::path& file, const std::string& key,
                      const std::vector<LineTemplate>& views) {
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(key);
  w.put(static_cast<std::uint32_t>(views.size()));
  for (const LineTemplate& t : views) {
    w.put(t.name);
    w.put(t.part);
    const Viewpoint v = t.viewpoint.value_or(Viewpoint{});
    w.put(static_cast<std::uint8_t>(t.viewpoint.has_value()));
    w.put(v.theta);
    w.put(v.phi);
    w.put(v.psi);
    w.put(static_cast<std::uint8_t>(v.rotation.has_value()));
    for (double r : v.rotation.value_or(std::array<double, 9>{})) w.put(r);
    w.put(static_cast<std::int32_t>(t.lines.size.width));
    w.put(static_cast<std::int32_t>(t.lines.size.height));
    w.put(static_cast<std::uint32_t>(t.lines.segments.size()));
    for (const LineSegment& s : t.lines.segments) {
      for (float f : {s.a.x, s.a.y, s.b.x, s.b.y}) w.put(f);
    }
    w.put(static_cast<std::uint32_t>(t.silhouette.size()));
    for (const cv::Point2f& p : t.silhouette) {
      w.put(p.x);
      w.put(p.y);
    }
  }
  write_file_atomically(file, w.bytes());
}

std::optional<std::vector<LineTemplate>> read_view_cache(const std::filesystem::path& file, const std::string& key,
                                                         std::string* why) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    *why = "no cache file '" + file.string() + "'";
    return std::nullopt;
  }
  Reader r(std::string(std::istreambuf_iterator<char>(in), {}));
  for (char c : kMagic) {
    if (r.get<char>() != c) {
      *why = "'" + file.string() + "' is not a view cache (or of an older format)";
      return std::nullopt;
    }
  }
  if (r.text() != key) {
    *why = "'" + file.string() + "' holds another mesh or other settings";
    return std::nullopt;
  }
  std::vector<LineTemplate> views(r.count());
  for (LineTemplate& t : views) {
    t.name = r.text();
    t.part = r.text();
    const bool has_viewpoint = r.get<std::uint8_t>() != 0;
    Viewpoint v;
    v.theta = r.get<double>();
    v.phi = r.get<double>();
    v.psi = r.get<double>();
    const bool has_rotation = r.get<std::uint8_t>() != 0;
    std::array<double, 9> R{};
    for (double& x : R) x = r.get<double>();
    if (has_rotation) v.rotation = R;
    if (has_viewpoint) t.viewpoint = v;
    t.lines.size = {r.get<std::int32_t>(), r.get<std::int32_t>()};
    t.lines.segments.resize(r.count());
    for (LineSegment& s : t.lines.segments) s = {{r.finite(), r.finite()}, {r.finite(), r.finite()}};
    t.silhouette.resize(r.count());
    for (cv::Point2f& p : t.silhouette) p = {r.finite(), r.finite()};
    if (!r.ok()) break;
  }
  if (!r.ok() || !r.at_end()) {
    *why = "'" + file.string() + "' is truncated or malformed";
    return std::nullopt;
  }
  return views;
}

}  // namespace vp::render
