#pragma once
// Running the vpipe executable from tests, and scratch folders of generated images.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace vp::test {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh folder for one test, removed when it ends.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("vpipe_test_" + std::string(info->test_suite_name()) + "_" + info->name() +
                                         "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

// `prefix vpipe args...` as shell words; `prefix` may set environment variables.
inline std::string vpipe_command(const std::vector<std::string>& args, const std::string& prefix) {
  std::string cmd = prefix + " " + quote(VP_TEST_VPIPE);
  for (const std::string& a : args) cmd += " " + quote(a);
  return cmd;
}

// Runs `script` with sh, handing it the files its stdout and stderr must go to ($1, $2).
inline Result run_script(const std::string& script) {
  static int counter = 0;
  const fs::path base =
      fs::temp_directory_path() / ("vpipe_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const int status = std::system(("sh -c " + quote(script) + " sh " + quote(out) + " " + quote(err)).c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// Runs `prefix vpipe args...` in a shell.
inline Result vpipe(const std::vector<std::string>& args, const std::string& prefix = "") {
  return run_script(vpipe_command(args, prefix) + " >\"$1\" 2>\"$2\"");
}

// Runs vpipe and sends it SIGINT once `started` (a file the run writes) is not empty, so that the
// signal never arrives before vpipe handles it, however slowly it starts on a loaded machine.
inline Result vpipe_interrupted_once(const std::vector<std::string>& args, const fs::path& started,
                                     const std::string& prefix = "") {
  return run_script(vpipe_command(args, prefix) + " >\"$1\" 2>\"$2\" & pid=$!; " +
                    "while kill -0 $pid 2>/dev/null && [ ! -s " + quote(started.string()) +
                    " ]; do sleep 0.02; done; " + "kill -INT $pid 2>/dev/null; wait $pid");
}

inline std::string with_test_plugins() { return "VP_PLUGIN_PATH=" + quote(VP_TEST_GOOD_PLUGINS); }

// `count` small synthetic images named img00.png, img01.png, ... (different content each).
inline void write_images(const fs::path& dir, int count) {
  fs::create_directories(dir);
  for (int i = 0; i < count; ++i) {
    cv::Mat m(48 + i, 64, CV_8UC3, cv::Scalar(200, 200, 200));
    cv::circle(m, cv::Point(20 + i, 24), 10 + i % 5, cv::Scalar(30, 40, 50), cv::FILLED);
    char name[32];
    std::snprintf(name, sizeof name, "img%02d.png", i);
    cv::imwrite((dir / name).string(), m);
  }
}

// A PNG cut off after its first bytes.
inline void write_truncated_png(const fs::path& file) {
  cv::Mat m(64, 64, CV_8UC3, cv::Scalar(1, 2, 3));
  std::vector<uchar> bytes;
  cv::imencode(".png", m, bytes);
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() / 3));
}

inline std::vector<nlohmann::json> read_jsonl(const fs::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

inline std::string pipeline_path(const std::string& name) { return std::string(VP_SOURCE_DIR) + "/pipelines/" + name; }

}  // namespace vp::test
