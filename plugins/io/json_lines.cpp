// Example config:
//   sinks:
//     - type: io.JsonLines
//       in: {stats: stats.values, edges: edges.map}
//       params: {path: "${output}/results.jsonl"}
//
// One JSON object per item, in input order:
//   {"item": "img01", "status": "ok", "views": [...], "outputs": {"stats": {...}}, "timings_ms": {...}}
//   {"item": "img02", "status": "error", "views": [...], "error": {"stage": "...", "message": "..."}, ...}
// The file is written as <path>.partial, one flushed line per item, and renamed to <path> only when
// the run completes; --resume keeps the "ok" records of an earlier run and reruns the others, if
// <path>.run says that run had the same pipeline, parameters and plugin versions.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <vp/run_record.hpp>

#include "stages.hpp"

namespace vp::io {

namespace fs = std::filesystem;

namespace {

double rounded_ms(double ms) { return std::round(ms * 1000.0) / 1000.0; }

class JsonLines final : public Sink {
 public:
  struct Settings {
    std::string path;
  };

  static void declare(Contract& c) {
    c.doc(
        "Writes one JSON object per item (name, status, outputs, per-stage timings) to a JSON-lines file, in input "
        "order.");
    c.any_inputs("Each connected input is written under 'outputs' with its port name");
    c.required_param("path", &Settings::path, "The results file (written as <path>.partial until the run completes)");
  }

  void open(const Params& p, const RunOptions& options) override {
    path_ = p.settings<Settings>().path;
    resume_file_ = path_;
    resume_file_ += ".resume";
    fs::path partial = path_;
    partial += ".partial";
    if (options.resume) {
      // Oldest first, so that newer records override: the last complete run, then what earlier
      // interrupted runs kept, then the latest interrupted run. That run's .partial is merged into
      // the .resume file, which is only deleted once this run's results are complete.
      load(path_);
      load(resume_file_);
      std::error_code ec;
      const bool interrupted = fs::exists(partial, ec);
      if (interrupted) load(partial);
      // Refused before anything is moved: the earlier run's files stay as they were.
      keep_run_identity(path_, options, !records_.empty());
      if (interrupted) {
        write_records(resume_file_);
        fs::remove(partial, ec);
      }
    } else {
      std::error_code ec;
      if (fs::exists(partial, ec)) {
        log_warning("io.JsonLines: replacing the partial results of an earlier interrupted run in '" +
                    partial.string() + "' (use --resume to keep them)");
      }
      // Records kept for an earlier resume belong to that series of runs, not to this fresh one.
      fs::remove(resume_file_, ec);
      keep_run_identity(path_, options, false);
    }
    out_.emplace(path_);
  }

  bool completed_items(std::vector<std::string>& keys) override {
    for (const auto& [key, line] : records_) keys.push_back(key);
    return true;
  }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status == ItemStatus::resumed) {
      out_->write_line(records_.at(report.item.key));
      return;
    }
    JsonText j;
    j.begin_object();
    j.field("item", report.item.key);
    j.field("status", to_string(report.status));
    j.key("views");
    j.begin_array();
    for (const View& v : report.item.views) j.value(v.path);
    j.end_array();
    j.key("outputs");
    j.begin_object();
    for (const std::string& port : ctx.input_ports()) {
      j.key(port);
      if (const Payload* p = ctx.find_input(port)) {
        write_json(*p, j);
      } else {
        j.null();
      }
    }
    j.end_object();
    if (report.status == ItemStatus::failed) {
      j.key("error");
      j.begin_object();
      j.field("stage", report.failed_stage);
      j.field("message", report.error);
      j.end_object();
    }
    if (!report.warnings.empty()) {
      j.key("warnings");
      j.begin_array();
      for (const std::string& w : report.warnings) j.value(w);
      j.end_array();
    }
    j.key("timings_ms");
    j.begin_object();
    for (const StageTiming& t : report.timings) j.field(t.stage, rounded_ms(t.milliseconds));
    j.end_object();
    j.end_object();
    out_->write_line(j.str());
  }

  void close(bool complete) override {
    if (!complete) {
      out_->abandon();
      log_info("io.JsonLines: the run did not complete; its results so far are in " + out_->partial_path().string());
      return;
    }
    out_->commit();
    std::error_code ec;
    fs::remove(resume_file_, ec);
  }

 private:
  // Reads the complete "ok" records of a results file; later files and lines override earlier.
  void load(const fs::path& file) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      if (in.eof()) break;  // a last line without its newline was cut off mid-write
      nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_object() || !j.contains("item") || !j["item"].is_string()) continue;
      std::string key = j["item"].get<std::string>();
      if (j.value("status", "") == "ok") {
        records_[key] = line;
      } else {
        records_.erase(key);
      }
    }
  }

  void write_records(const fs::path& file) const {
    std::string all;
    for (const auto& [key, line] : records_) all += line + "\n";
    write_file_atomically(file, all);
  }

  fs::path path_, resume_file_;
  std::map<std::string, std::string> records_;  // item -> its earlier "ok" record
  std::optional<PartialFile> out_;
};

}  // namespace

void register_json_lines(Registrar& r) { r.sink<JsonLines>("io.JsonLines"); }

}  // namespace vp::io
