// vp_make_shapes OUTDIR [--count N] [--views K] [--size WxH] [--seed S]
//
// Writes a folder of synthetic photos of flat furniture parts (panels with holes, L-brackets,
// discs, dowels) — dark shapes on a lit, noisy background, each at its own position, scale and
// rotation — so that the example pipelines run on data the project makes itself. With --views K,
// each part is shot K times (<part>_cam<k>.png), for multi-view pipelines.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>
#include <vp/error.hpp>
#include <vp/files.hpp>

namespace {

struct Options {
  std::string out;
  int count = 12;
  int views = 1;
  cv::Size size{320, 240};
  std::uint64_t seed = 1;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "vp_make_shapes: %s\nusage: vp_make_shapes OUTDIR [--count N] [--views K] [--size WxH] [--seed S]\n",
               why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + a).c_str());
      return argv[++i];
    };
    if (a == "--count") {
      o.count = std::atoi(value().c_str());
    } else if (a == "--views") {
      o.views = std::atoi(value().c_str());
    } else if (a == "--seed") {
      o.seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--size") {
      std::string v = value();
      if (std::sscanf(v.c_str(), "%dx%d", &o.size.width, &o.size.height) != 2) usage("--size expects WxH");
    } else if (!a.empty() && a[0] == '-') {
      usage(("unknown option " + a).c_str());
    } else {
      o.out = a;
    }
  }
  if (o.out.empty()) usage("no output folder given");
  if (o.count < 1 || o.views < 1 || o.size.width < 32 || o.size.height < 32)
    usage("count and views must be >= 1, size >= 32x32");
  return o;
}

// A part's outline in its own frame, about 1 unit across, with its holes.
struct Part {
  std::vector<cv::Point2f> outline;
  std::vector<std::pair<cv::Point2f, float>> holes;  // centre, radius
};

Part make_part(int kind) {
  switch (kind % 4) {
    case 0:  // panel with two holes
      return {{{-0.5f, -0.3f}, {0.5f, -0.3f}, {0.5f, 0.3f}, {-0.5f, 0.3f}},
              {{{-0.3f, 0.f}, 0.07f}, {{0.3f, 0.f}, 0.07f}}};
    case 1:  // L-bracket with a hole
      return {{{-0.5f, -0.5f}, {-0.2f, -0.5f}, {-0.2f, 0.2f}, {0.5f, 0.2f}, {0.5f, 0.5f}, {-0.5f, 0.5f}},
              {{{-0.35f, 0.35f}, 0.06f}}};
    case 2: {  // disc with a centre hole
      Part p;
      for (int k = 0; k < 48; ++k) {
        float t = static_cast<float>(k) * static_cast<float>(CV_2PI) / 48.f;
        p.outline.emplace_back(0.45f * std::cos(t), 0.45f * std::sin(t));
      }
      p.holes.push_back({{0.f, 0.f}, 0.1f});
      return p;
    }
    default:  // dowel
      return {{{-0.5f, -0.08f}, {0.5f, -0.08f}, {0.5f, 0.08f}, {-0.5f, 0.08f}}, {}};
  }
}

cv::Mat shoot(const Part& part, const cv::Size& size, cv::RNG& rng) {
  cv::Mat img(size, CV_8UC3);
  // A lit background: a gentle gradient plus sensor noise.
  for (int y = 0; y < size.height; ++y) {
    auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < size.width; ++x) {
      int base = 190 + 40 * x / size.width - 20 * y / size.height;
      row[x] = cv::Vec3b(cv::saturate_cast<uchar>(base), cv::saturate_cast<uchar>(base + 5),
                         cv::saturate_cast<uchar>(base + 10));
    }
  }
  float scale = static_cast<float>(std::min(size.width, size.height)) * rng.uniform(0.45f, 0.75f);
  float angle = rng.uniform(0.f, static_cast<float>(CV_2PI));
  cv::Point2f centre(static_cast<float>(size.width) * rng.uniform(0.4f, 0.6f),
                     static_cast<float>(size.height) * rng.uniform(0.4f, 0.6f));
  auto place = [&](cv::Point2f p) {
    float c = std::cos(angle), s = std::sin(angle);
    return cv::Point(cvRound(centre.x + scale * (c * p.x - s * p.y)), cvRound(centre.y + scale * (s * p.x + c * p.y)));
  };
  std::vector<cv::Point> outline;
  for (const cv::Point2f& p : part.outline) outline.push_back(place(p));
  cv::Scalar wood(40 + rng.uniform(0, 30), 60 + rng.uniform(0, 30), 90 + rng.uniform(0, 30));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{outline}, wood, cv::LINE_AA);
  for (const auto& [c, r] : part.holes)
    cv::circle(img, place(c), cvRound(r * scale), cv::Scalar(200, 205, 210), cv::FILLED, cv::LINE_AA);
  cv::Mat noise(size, CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  cv::Mat noisy;
  img.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(img, CV_8UC3);
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  cv::RNG rng(o.seed);
  const char* kinds[] = {"panel", "bracket", "disc", "dowel"};
  try {
    for (int i = 0; i < o.count; ++i) {
      Part part = make_part(i);
      for (int v = 0; v < o.views; ++v) {
        char name[96];
        if (o.views == 1) {
          std::snprintf(name, sizeof name, "%s_%03d.png", kinds[i % 4], i);
        } else {
          std::snprintf(name, sizeof name, "%s_%03d_cam%d.png", kinds[i % 4], i, v);
        }
        std::vector<uchar> png;
        cv::imencode(".png", shoot(part, o.size, rng), png);
        vp::write_file_atomically(std::filesystem::path(o.out) / name,
                                  std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
      }
    }
  } catch (const vp::Error& e) {
    std::fprintf(stderr, "vp_make_shapes: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %d image(s) of %d part(s) to %s\n", o.count * o.views, o.count, o.out.c_str());
  return 0;
}
