#include "view_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <opencv2/core.hpp>
#include <sstream>
#include <type_traits>
#include <vp/error.hpp>
#include <vp/files.hpp>
#include <vp/image_files.hpp>

namespace vp::render {

namespace {

constexpr char kMagic[8] = {'V', 'P', 'V', 'I', 'E', 'W', 'S', '2'};
constexpr std::uint32_t kMaxCount = 1u << 24;     // more of anything than a sane cache holds: malformed
constexpr std::uintmax_t kMaxBytes = 1ull << 30;  // a view sphere of a million views is a few hundred MB
constexpr float kMaxCoordinate = 1e6f;            // pixels: beyond this a point is garbage
constexpr int kMaxLookSide = 1024;                // render.ViewSphere's look_size at most
// All looks' pixels together: PNG compresses a blank image 1000:1, so the file's size bounds little.
constexpr std::uint64_t kMaxLookPixels = 1ull << 28;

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
  // Bytes with their count before them: at most `limit`, and what the bytes left can hold.
  std::string text(std::size_t limit = kMaxCount) {
    const auto n = get<std::uint32_t>();
    if (!ok_ || n > limit || n > bytes_.size() - at_) {
      ok_ = false;
      return {};
    }
    std::string out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }
  // A count of elements that take at least `smallest` bytes each: what the bytes left can hold.
  std::uint32_t count(std::size_t smallest = 1) {
    const auto n = get<std::uint32_t>();
    if (n > kMaxCount || n * smallest > bytes_.size() - at_) ok_ = false;
    return ok_ ? n : 0;
  }
  float coordinate() {
    const auto v = get<float>();
    if (!(std::abs(v) <= kMaxCoordinate)) ok_ = false;  // also NaN
    return v;
  }
  double finite() {
    const auto v = get<double>();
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

// Whether `png` is a PNG of 8-bit RGBA pixels, `size` (±1 pixel), by its header: checked before
// decoding, so that a hostile header can claim neither another format nor a huge image.
bool is_look_png(const std::string& png, cv::Size size) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 33 || std::memcmp(png.data(), kSignature, 8) != 0 || png.compare(12, 4, "IHDR") != 0) return false;
  auto big_endian = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  const std::uint32_t width = big_endian(16), height = big_endian(20);
  const int depth = static_cast<unsigned char>(png[24]), colour_type = static_cast<unsigned char>(png[25]);
  return depth == 8 && colour_type == 6 && width <= kMaxLookSide && height <= kMaxLookSide &&
         std::abs(static_cast<int>(width) - size.width) <= 1 && std::abs(static_cast<int>(height) - size.height) <= 1;
}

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

void write_view_cache(const std::filesystem::path& file, const std::string& key, const CachedViews& cached) {
  const std::vector<LineTemplate>& views = cached.views;
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(key);
  w.put(static_cast<std::uint32_t>(views.size()));
  for (const LineTemplate& t : views) {
    w.put(t.name);
    w.put(t.part);
    const vp::Viewpoint v = t.viewpoint.value_or(vp::Viewpoint{});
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
  // The looks as PNG, the silhouette in the alpha channel.
  w.put(static_cast<std::uint32_t>(cached.looks.size()));
  for (const ViewLook& look : cached.looks) {
    w.put(look.theta);
    w.put(look.phi);
    w.put(look.scale);
    cv::Mat bgra;
    cv::merge(std::vector<cv::Mat>{look.colour, look.mask}, bgra);
    std::vector<uchar> png;
    encode_image(bgra, ".png", png);
    w.put(std::string(png.begin(), png.end()));
  }
  write_file_atomically(file, w.bytes());
}

std::optional<CachedViews> read_view_cache(const std::filesystem::path& file, const std::string& key,
                                           std::string* why) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    *why = "no cache file '" + file.string() + "'";
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  std::ifstream in(file, std::ios::binary);
  if (ec || size > kMaxBytes || !in) {
    *why = "'" + file.string() + "' cannot be read, or is larger than any view cache";
    return std::nullopt;
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    *why = "'" + file.string() + "' changed while it was read";
    return std::nullopt;
  }
  Reader r(std::move(bytes));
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
  // The smallest record: two empty names, the flags, 12 doubles, the size and two empty counts.
  std::vector<LineTemplate> views(r.count(4 + 4 + 1 + 3 * 8 + 1 + 9 * 8 + 8 + 4 + 4));
  for (LineTemplate& t : views) {
    t.name = r.text();
    t.part = r.text();
    const bool has_viewpoint = r.get<std::uint8_t>() != 0;
    vp::Viewpoint v;
    v.theta = r.finite();
    v.phi = r.finite();
    v.psi = r.finite();
    const bool has_rotation = r.get<std::uint8_t>() != 0;
    std::array<double, 9> R{};
    for (double& x : R) x = r.finite();
    if (has_rotation) v.rotation = R;
    if (has_viewpoint) t.viewpoint = v;
    t.lines.size = {r.get<std::int32_t>(), r.get<std::int32_t>()};
    if (t.lines.size.width < 1 || t.lines.size.height < 1 || t.lines.size.width > 65536 ||
        t.lines.size.height > 65536) {
      break;  // not a view: malformed
    }
    t.lines.segments.resize(r.count(16));
    for (LineSegment& s : t.lines.segments) s = {{r.coordinate(), r.coordinate()}, {r.coordinate(), r.coordinate()}};
    t.silhouette.resize(r.count(8));
    for (cv::Point2f& p : t.silhouette) p = {r.coordinate(), r.coordinate()};
    if (!r.ok()) break;
  }
  const bool sizes_sound = std::all_of(views.begin(), views.end(), [](const LineTemplate& t) {
    return t.lines.size.width >= 1 && t.lines.size.height >= 1;
  });
  CachedViews out;
  // The looks: none, or one per view, each a PNG of 4 channels no larger than a look can be.
  const std::uint32_t looks = r.ok() && sizes_sound ? r.count(3 * 8 + 4) : 0;
  bool looks_sound = looks == 0 || looks == views.size();
  std::uint64_t look_pixels = 0;
  for (std::uint32_t k = 0; k < looks && looks_sound && r.ok(); ++k) {
    ViewLook look;
    look.theta = r.finite();
    look.phi = r.finite();
    look.scale = r.finite();
    const std::string png = r.text(static_cast<std::size_t>(kMaxLookSide) * kMaxLookSide * 4 + 4096);
    if (!r.ok() || !(look.scale > 0 && look.scale <= 1)) break;
    // A look is its view's frame times its scale.
    const cv::Size view = views[k].lines.size;
    const cv::Size expected(static_cast<int>(std::lround(view.width * look.scale)),
                            static_cast<int>(std::lround(view.height * look.scale)));
    look_pixels += static_cast<std::uint64_t>(expected.width) * static_cast<std::uint64_t>(expected.height);
    cv::Mat bgra;
    if (look_pixels <= kMaxLookPixels && is_look_png(png, expected)) {
      try {  // through vpipe's libpng handlers: a damaged look is a stale cache, never a line on stderr
        DecoderWarnings ignored;
        bgra = decode_image_bytes(std::vector<uchar>(png.begin(), png.end()), "a look", ReadMode::unchanged, ignored);
      } catch (const Error&) {
        bgra.release();
      }
    }
    if (bgra.empty() || bgra.type() != CV_8UC4 || bgra.cols > kMaxLookSide || bgra.rows > kMaxLookSide) {
      looks_sound = false;
      break;
    }
    std::vector<cv::Mat> channels;
    cv::split(bgra, channels);
    look.mask = channels[3];
    channels.pop_back();
    cv::merge(channels, look.colour);
    out.looks.push_back(std::move(look));
  }
  if (!r.ok() || !r.at_end() || !sizes_sound || !looks_sound || out.looks.size() != looks) {
    *why = "'" + file.string() + "' is truncated or malformed";
    return std::nullopt;
  }
  out.views = std::move(views);
  return out;
}

}  // namespace vp::render
