#include <fstream>
#include <map>
#include <sstream>
#include <vp/files.hpp>
#include <vp/log.hpp>
#include <vp/run_record.hpp>

namespace vp {

namespace {

std::map<std::string, std::string> lines_of(const std::string& identity) {
  std::map<std::string, std::string> out;
  std::istringstream in(identity);
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos) out[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return out;
}

// At most five differences, as "`key` was X, is Y".
std::string differences(const std::string& then, const std::string& now) {
  const std::map<std::string, std::string> a = lines_of(then), b = lines_of(now);
  std::vector<std::string> found;
  std::size_t count = 0;
  auto note = [&](std::string text) {
    if (++count <= 5) found.push_back(std::move(text));
  };
  for (const auto& [key, was] : a) {
    auto it = b.find(key);
    if (it == b.end()) {
      note("`" + key + "` was " + was + ", is gone");
    } else if (it->second != was) {
      note("`" + key + "` was " + was + ", is " + it->second);
    }
  }
  for (const auto& [key, is] : b) {
    if (!a.count(key)) note("`" + key + "` is new (" + is + ")");
  }
  std::string text;
  for (const std::string& f : found) text += (text.empty() ? "" : "; ") + f;
  if (count > found.size()) text += "; and " + std::to_string(count - found.size()) + " more";
  return text;
}

}  // namespace

void keep_run_identity(const std::filesystem::path& results, const RunOptions& options, bool has_earlier_records) {
  if (options.identity.empty()) return;
  std::filesystem::path file = results;
  file += ".run";
  if (options.resume && has_earlier_records) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      log_warning("--resume: '" + file.string() +
                  "' is missing, so vpipe cannot check that the results beside it came from this pipeline with these "
                  "parameters; keeping them");
    } else {
      const std::string then((std::istreambuf_iterator<char>(in)), {});
      if (then != options.identity) {
        const std::string what = differences(then, options.identity);
        throw Error("--resume: the results in '" + results.string() + "' come from another run (" +
                    (what.empty() ? std::string("its record differs") : what) +
                    "): run without --resume to start over, or resume with that run's pipeline and --set values");
      }
    }
  }
  write_file_atomically(file, options.identity);
}

}  // namespace vp
