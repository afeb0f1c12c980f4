// vpipe's own image codecs (vp_codecs.so: JPEG and PNG through libjpeg and libpng with our handlers,
// PNM, PNG encoding) against OpenCV's imgcodecs on the same images, alternated in one run: the
// median of 31 decodes (cv::imread against vp::decode_image_file) or encodes (cv::imencode against
// vp::encode_image) each, and their ratio. Ours must cost nothing; the pixels and bytes are the
// same (tests/engine).
//   vp_image_decode_bench [FILE...]   (a generated photo as JPEG and PNG, a drawing as PNG and PGM, first)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>
#include <vp/image_files.hpp>

namespace {

using Clock = std::chrono::steady_clock;

template <class Code>
double ms_of(Code&& code) {
  const Clock::time_point start = Clock::now();
  if (!code()) std::abort();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void compare(const std::string& label, const std::string& path, vp::ReadMode mode, int flags) {
  std::vector<double> ours, opencv;
  for (int run = 0; run < 31; ++run) {
    opencv.push_back(ms_of([&] { return !cv::imread(path, flags).empty(); }));
    ours.push_back(ms_of([&] { return !vp::decode_image_file(path, mode).empty(); }));
  }
  const double a = median(opencv), b = median(ours);
  std::printf("%-40s cv::imread %7.2f ms   decode_image_file %7.2f ms   ratio %.2f\n", label.c_str(), a, b, b / a);
}

void compare_encoding(const std::string& label, const cv::Mat& image) {
  std::vector<double> ours, opencv;
  std::vector<uchar> bytes;
  for (int run = 0; run < 31; ++run) {
    opencv.push_back(ms_of([&] { return cv::imencode(".png", image, bytes); }));
    ours.push_back(ms_of([&] {
      vp::encode_image(image, ".png", bytes);
      return !bytes.empty();
    }));
  }
  const double a = median(opencv), b = median(ours);
  std::printf("%-40s cv::imencode %7.2f ms encode_image %7.2f ms        ratio %.2f\n", label.c_str(), a, b, b / a);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vp_image_decode_bench";
  std::filesystem::create_directories(dir);
  cv::Mat photo(1080, 1920, CV_8UC3);
  for (int y = 0; y < photo.rows; ++y)
    for (int x = 0; x < photo.cols; ++x)
      photo.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x / 8), uchar(y / 5), uchar(x ^ y));
  cv::GaussianBlur(photo, photo, {0, 0}, 2);
  const std::string jpeg = (dir / "photo_1080p.jpg").string(), png = (dir / "photo_1080p.png").string();
  cv::imwrite(jpeg, photo, {cv::IMWRITE_JPEG_QUALITY, 90});
  cv::imwrite(png, photo);
  // A manual's line drawing: black strokes on white, as the detect pipelines read them.
  cv::Mat drawing(1200, 1600, CV_8UC1, cv::Scalar(255));
  for (int k = 0; k < 60; ++k)
    cv::line(drawing, {(k * 397) % 1600, (k * 211) % 1200}, {(k * 613) % 1600, (k * 151) % 1200}, 0, 2, cv::LINE_AA);
  const std::string lines = (dir / "drawing.png").string(), edge_map = (dir / "drawing.pgm").string();
  cv::imwrite(lines, drawing);
  cv::imwrite(edge_map, drawing);
  std::vector<std::pair<std::string, std::string>> files = {{"generated 1920x1080 JPEG q90", jpeg},
                                                            {"generated 1920x1080 PNG", png},
                                                            {"drawing 1600x1200 PNG", lines},
                                                            {"drawing 1600x1200 PGM", edge_map}};
  for (int i = 1; i < argc; ++i) files.emplace_back(std::filesystem::path(argv[i]).filename().string(), argv[i]);
  for (const auto& [label, path] : files) {
    compare(label + " colour", path, vp::ReadMode::color, cv::IMREAD_COLOR);
    compare(label + " grayscale", path, vp::ReadMode::grayscale, cv::IMREAD_GRAYSCALE);
  }
  compare_encoding("PNG of the 1920x1080 photo", photo);
  compare_encoding("PNG of the 1600x1200 drawing", drawing);
  std::filesystem::remove_all(dir);
}
