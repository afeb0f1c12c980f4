// Reads a pipeline file with yaml-cpp into a PipelineDocument. Reports every problem it finds,
// with its location, and keeps going so that one run of `vpipe validate` shows them all.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "pipeline/document.hpp"
#include "pipeline/suggest.hpp"
#include "util/join.hpp"
#include "util/names.hpp"

namespace vp::engine {

namespace {

// Why `id` is no stage or map id, or "".
std::string id_problem(const std::string& id) {
  if (id.size() > kMaxNameLength) {
    return "'" + shown_name(id) + "' is too long: at most " + std::to_string(kMaxNameLength) + " characters";
  }
  if (!is_stage_id(id)) return "'" + id + "' must be a name of letters, digits, '_' and '-'";
  return {};
}

// Deeper flow nesting than this is not a pipeline (one needs 3 or 4 levels), and yaml-cpp's
// recursive parser would only say "bad file" about it.
constexpr int kMaxFlowDepth = 64;

// Longer than any path or value a pipeline needs: defaults made of other defaults could otherwise
// double at every level.
constexpr std::size_t kMaxVariableLength = 65536;

// Where flow collections ([ or {, outside quotes and comments) nest deeper than kMaxFlowDepth.
std::optional<SourceLocation> too_deep(const std::string& text, const std::string& file) {
  int depth = 0, line = 1, column = 0;
  char quote = 0;
  bool comment = false;
  for (char c : text) {
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth) return SourceLocation{file, line, column};
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

class Reader {
 public:
  Reader(std::string file, const ReadOptions& options, Diagnostics& d)
      : file_(std::move(file)), options_(options), diag_(d) {}

  PipelineDocument read(const std::string& text) {
    doc_.file = file_;
    if (auto deep = too_deep(text, file_)) {
      diag_.error(*deep, "",
                  "malformed YAML: collections nested more than " + std::to_string(kMaxFlowDepth) + " levels deep");
      return doc_;
    }
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      diag_.error(at(e.mark), "", "malformed YAML: " + e.msg);
      return doc_;
    }
    if (root.IsNull()) {
      diag_.error({file_, 1, 1}, "", "the pipeline file is empty (expected 'vpipe: 1', a source, stages and sinks)");
      return doc_;
    }
    if (!root.IsMap()) {
      diag_.error(at(root.Mark()), "", "a pipeline must be a mapping with the keys vpipe, source, stages and sinks");
      return doc_;
    }
    check_keys(root, {"vpipe", "name", "doc", "variables", "source", "stages", "sinks"}, "");
    if (!read_version(root)) return doc_;  // another schema: what follows cannot be read as ours
    read_variables(root["variables"]);
    if (YAML::Node n = root["name"]; n) doc_.name = scalar(n, "", "name");
    if (YAML::Node n = root["doc"]; n) doc_.doc = scalar(n, "", "doc");

    if (YAML::Node src = root["source"]; src && !src.IsNull()) {
      doc_.source = read_node(src, NodeKind::source, 0, "");
    } else {
      diag_.error(at(root.Mark()), "", "no 'source:' (for example {type: io.ImageFolder, params: {dir: ${input}}})");
    }
    read_stages(root["stages"], "");
    read_sinks(root["sinks"]);
    apply_overrides();
    return doc_;
  }

 private:
  SourceLocation at(const YAML::Mark& m) const {
    if (m.is_null()) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }

  bool read_version(const YAML::Node& root) {
    YAML::Node v = root["vpipe"];
    if (!v) {
      diag_.error(at(root.Mark()), "", "missing schema version: the file must start with 'vpipe: 1'");
      return true;  // read the rest as version 1, so that its errors are reported too
    }
    if (!v.IsScalar() || v.Scalar() != std::to_string(kSchemaVersion)) {
      std::string shown = v.IsScalar() ? v.Scalar() : std::string("a non-scalar");
      diag_.error(at(v.Mark()), "",
                  "unsupported schema version '" + shown +
                      "' (this vpipe reads 'vpipe: " + std::to_string(kSchemaVersion) + "')");
      return false;
    }
    return true;
  }

  // `variables:` maps each name to a default (`scale: 0.5`), to nothing (a value the run must be
  // given), or to {default, doc, required}. Defaults may use other variables.
  void read_variables(const YAML::Node& vars) {
    for (const char* builtin : {"input", "output"})
      variables_[builtin] = Variable{};  // required, set by --input/--output
    if (!vars || vars.IsNull()) return;
    if (!vars.IsMap()) {
      diag_.error(at(vars.Mark()), "", "'variables' must map names to defaults or to {default, doc, required}");
      return;
    }
    check_duplicates(vars, "", "variable");
    for (auto it = vars.begin(); it != vars.end(); ++it) {
      const std::string name = it->first.Scalar();
      Variable v;
      const YAML::Node value = it->second;  // a handle: it->second is a temporary
      if (value.IsScalar()) {
        v.default_text = value.Scalar();
        v.default_at = at(value.Mark());
      } else if (value.IsMap()) {
        check_keys(value, {"default", "doc", "required"}, "");
        if (YAML::Node d = value["doc"]; d && d.IsScalar()) v.doc = d.Scalar();
        if (YAML::Node d = value["default"]; d) {
          if (d.IsScalar()) {
            v.default_text = d.Scalar();
            v.default_at = at(d.Mark());
          } else {
            diag_.error(at(d.Mark()), "", "variable '" + name + "': 'default' must be a single value");
          }
        }
        if (YAML::Node r = value["required"]; r) {
          bool required = r.IsScalar() && (r.Scalar() == "true" || r.Scalar() == "yes");
          if (!required && !v.default_text) {
            diag_.error(at(r.Mark()), "", "variable '" + name + "' is not required but has no default");
          }
          if (required && v.default_text) {
            diag_.error(at(r.Mark()), "", "variable '" + name + "' is required but has a default");
          }
        }
      } else if (!value.IsNull()) {  // null: required, no default
        diag_.error(at(value.Mark()), "",
                    "variable '" + name + "' must have a default value or {default, doc, required}");
        continue;
      }
      variables_[name] = std::move(v);
    }
  }

  // Whether `list` has entries to read: false when there is none, or after saying it is no list.
  bool has_entries(const YAML::Node& list, const char* what) {
    if (!list || list.IsNull()) return false;
    if (list.IsSequence()) return true;
    diag_.error(at(list.Mark()), "", std::string("'") + what + "' must be a list (each entry starting with '-')");
    return false;
  }

  void read_stages(const YAML::Node& list, const std::string& map) {
    if (!has_entries(list, "stages")) return;
    for (const YAML::Node& n : list) {
      if (n.IsMap() && n["map"]) {
        read_map(n, map);
      } else if (auto node = read_node(n, NodeKind::stage, 0, map)) {
        doc_.stages.push_back(std::move(*node));
      }
    }
  }

  void read_sinks(const YAML::Node& list) {
    if (!has_entries(list, "sinks")) return;
    int index = 0;
    for (const YAML::Node& n : list) {
      if (auto node = read_node(n, NodeKind::sink, index++, "")) doc_.sinks.push_back(std::move(*node));
    }
  }

  // `- {id: each_view, map: source.views, stages: [...]}`
  void read_map(const YAML::Node& n, const std::string& outer) {
    MapSpec m;
    m.at = at(n.Mark());
    check_keys(n, {"id", "map", "stages", "doc"}, "");
    if (YAML::Node id = n["id"]; id) {
      m.id = scalar(id, "", "id");
      m.id_at = at(id.Mark());
      if (std::string problem = id_problem(m.id); !problem.empty()) diag_.error(m.id_at, "", "map id " + problem);
    } else {
      diag_.error(m.at, "", "map has no 'id' (its stages take each view's value from '<id>.each')");
    }
    if (!outer.empty()) {
      diag_.error(m.at, m.id, "a map cannot run inside another map ('" + outer + "'): map over the views once");
      return;
    }
    YAML::Node over = n["map"];
    m.over.port = "map";
    m.over.port_at = at(over.Mark());
    m.over.value_at = at(over.Mark());
    std::string from = scalar(over, m.id, "map");
    if (!split_reference(from, m.over)) {
      diag_.error(m.over.value_at, m.id,
                  "map: '" + from + "' is not of the form 'stage.port' (for example source.views)");
    }
    YAML::Node stages = n["stages"];
    if (!stages || !stages.IsSequence() || stages.size() == 0) {
      diag_.error(m.at, m.id, "a map needs a list of 'stages' to run once per view");
    } else {
      read_stages(stages, m.id);
    }
    doc_.maps.push_back(std::move(m));
  }

  std::optional<NodeSpec> read_node(const YAML::Node& n, NodeKind kind, int index, const std::string& map) {
    if (!n.IsMap()) {
      diag_.error(at(n.Mark()), "", "a stage must be a mapping with 'id', 'type', 'in' and 'params'");
      return std::nullopt;
    }
    NodeSpec node;
    node.kind = kind;
    node.map = map;
    node.at = at(n.Mark());
    switch (kind) {
      case NodeKind::source:
        check_keys(n, {"type", "params", "doc"}, "source");
        node.id = "source";
        node.id_at = node.at;
        break;
      case NodeKind::stage: check_keys(n, {"id", "type", "in", "params", "doc"}, ""); break;
      case NodeKind::sink:
        check_keys(n, {"id", "type", "in", "params", "doc"}, "");
        node.id = "sink" + std::to_string(index + 1);
        node.id_at = node.at;
        break;
    }
    if (YAML::Node id = n["id"]; id) {
      node.id = scalar(id, "", "id");
      node.id_at = at(id.Mark());
      if (std::string problem = id_problem(node.id); !problem.empty()) {
        diag_.error(node.id_at, "", "stage id " + problem);
      }
    } else if (kind == NodeKind::stage) {
      diag_.error(node.at, "", "stage has no 'id'");
    }
    node.type_at = node.at;  // an empty or missing type is reported by the validator
    if (YAML::Node type = n["type"]; type) {
      node.type = scalar(type, node.id, "type");
      node.type_at = at(type.Mark());
    }
    read_inputs(n["in"], node);
    read_params(n["params"], node);
    return node;
  }

  static bool split_reference(const std::string& from, Wire& w) {
    auto dot = from.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == from.size()) return false;
    w.from_node = from.substr(0, dot);
    w.from_port = from.substr(dot + 1);
    return true;
  }

  void read_inputs(const YAML::Node& in, NodeSpec& node) {
    if (!in || in.IsNull()) return;
    if (!in.IsMap()) {
      diag_.error(at(in.Mark()), node.label(), "'in' must map input ports to 'stage.port'");
      return;
    }
    check_duplicates(in, node.label(), "input");
    for (auto it = in.begin(); it != in.end(); ++it) {
      Wire w;
      w.port = it->first.Scalar();
      w.port_at = at(it->first.Mark());
      w.value_at = at(it->second.Mark());
      std::string from = scalar(it->second, node.label(), "input '" + w.port + "'");
      if (!split_reference(from, w)) {
        diag_.error(w.value_at, node.label(), "input '" + w.port + "': '" + from + "' is not of the form 'stage.port'");
        continue;
      }
      node.inputs.push_back(std::move(w));
    }
  }

  void read_params(const YAML::Node& params, NodeSpec& node) {
    if (!params || params.IsNull()) return;
    if (!params.IsMap()) {
      diag_.error(at(params.Mark()), node.label(), "'params' must map parameter names to values");
      return;
    }
    check_duplicates(params, node.label(), "parameter");
    for (auto it = params.begin(); it != params.end(); ++it) {
      ParamSetting p;
      p.name = it->first.Scalar();
      p.key_at = at(it->first.Mark());
      p.value_at = at(it->second.Mark());
      p.scalar = it->second.IsScalar();
      if (p.scalar) p.text = substitute(it->second.Scalar(), p.value_at, node.label(), &p.placeholder);
      node.params.push_back(std::move(p));
    }
  }

  // Reports unknown and repeated keys of a mapping.
  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& stage) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) {
        diag_.error(at(it->first.Mark()), stage, "keys must be plain names");
        continue;
      }
      const std::string& key = it->first.Scalar();
      if (!seen.insert(key).second) diag_.error(at(it->first.Mark()), stage, "duplicate key '" + key + "'");
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        diag_.error(at(it->first.Mark()), stage, "unknown key '" + key + "'" + did_you_mean(key, allowed));
      }
    }
  }

  void check_duplicates(const YAML::Node& map, const std::string& stage, const char* what) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (it->first.IsScalar() && !seen.insert(it->first.Scalar()).second) {
        diag_.error(at(it->first.Mark()), stage, std::string(what) + " '" + it->first.Scalar() + "' given twice");
      }
    }
  }

  std::string scalar(const YAML::Node& n, const std::string& stage, const std::string& what) {
    if (!n.IsScalar()) {
      diag_.error(at(n.Mark()), stage, what + " must be a single value");
      return {};
    }
    return substitute(n.Scalar(), at(n.Mark()), stage, nullptr);
  }

  // Replaces ${name} with the variable's value and $$ with $. `placeholder` (if given) is set
  // when a variable without a value was replaced by its placeholder.
  std::string substitute(const std::string& text, const SourceLocation& where, const std::string& stage,
                         bool* placeholder) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
      if (text.compare(i, 2, "$$") == 0) {
        out += '$';
        i += 2;
        continue;
      }
      if (text.compare(i, 2, "${") != 0) {
        out += text[i++];
        continue;
      }
      std::size_t close = text.find('}', i);
      if (close == std::string::npos) {
        diag_.error(where, stage, "unterminated variable reference in '" + text + "' (write $$ for a literal $)");
        return out + text.substr(i);
      }
      std::string name = text.substr(i + 2, close - i - 2);
      i = close + 1;
      out += value_of(name, where, stage, placeholder);
    }
    return out;
  }

  // A declared variable: required when it has no default.
  struct Variable {
    std::string doc;
    std::optional<std::string> default_text;  // as written, variables not yet substituted
    SourceLocation default_at;
  };

  std::string value_of(const std::string& name, const SourceLocation& where, const std::string& stage,
                       bool* placeholder) {
    used_.insert(name);
    if (auto v = options_.set.find(name); v != options_.set.end()) return v->second;
    auto var = variables_.find(name);
    if (var == variables_.end()) {
      diag_.error(where, stage, undefined_message(name));
      return {};
    }
    const Variable& v = var->second;
    if (v.default_text) {
      if (auto done = expanded_.find(name); done != expanded_.end()) {  // once: defaults may use each other often
        if (placeholder != nullptr && done->second.placeholder) *placeholder = true;
        return done->second.value;
      }
      if (std::find(expanding_.begin(), expanding_.end(), name) != expanding_.end()) {
        diag_.error(
            v.default_at, "",
            "variable '" + name + "' is defined in terms of itself: " + join(expanding_, " -> ") + " -> " + name);
        return {};
      }
      expanding_.push_back(name);
      Expanded e;
      e.value = substitute(*v.default_text, v.default_at, "", &e.placeholder);
      expanding_.pop_back();
      if (e.value.size() > kMaxVariableLength) {
        diag_.error(
            v.default_at, "",
            "variable '" + name + "' expands to more than " + std::to_string(kMaxVariableLength) + " characters");
        e.value.clear();
      }
      if (placeholder != nullptr && e.placeholder) *placeholder = true;
      return expanded_.emplace(name, std::move(e)).first->second.value;
    }
    const bool io = name == "input" || name == "output";
    const std::string how = io ? "--" + name + " DIR" : "--set " + name + "=VALUE";
    const std::string what = v.doc.empty() ? "" : " (" + v.doc + ")";
    if (!options_.placeholders) {
      diag_.error(where, stage, "variable '${" + name + "}' has no value: pass " + how + what);
      return {};
    }
    if (placeholder != nullptr) *placeholder = true;
    if (!io &&
        std::none_of(doc_.needed.begin(), doc_.needed.end(), [&](const NeededVariable& n) { return n.name == name; })) {
      doc_.needed.push_back({name, v.doc});
      diag_.note(where, "", "a run needs " + how + what);
    }
    return "<" + name + ">";
  }

  std::string undefined_message(const std::string& name) const {
    std::string msg = "undefined variable '${" + name + "}'";
    std::vector<std::string> known;
    for (const auto& [k, v] : variables_) known.push_back(k);
    std::string hint = did_you_mean(name, known);
    return msg + (hint.empty() ? " (declare it under 'variables:' or pass --set " + name + "=VALUE)" : hint);
  }

  // Applies `--set stage.param=value` and checks that every other --set names a variable.
  void apply_overrides() {
    const SourceLocation cli{"<command line>", 0, 0};
    std::vector<NodeSpec*> nodes;
    if (doc_.source) nodes.push_back(&*doc_.source);
    for (NodeSpec& n : doc_.stages) nodes.push_back(&n);
    for (NodeSpec& n : doc_.sinks) nodes.push_back(&n);
    for (const auto& [key, value] : options_.set) {
      auto dot = key.find('.');
      if (dot == std::string::npos) {
        if (key == "input" || key == "output") {
          if (!used_.count(key)) {
            diag_.warning(cli, "", "--" + key + " is given but the pipeline does not use ${" + key + "}");
          }
        } else if (!used_.count(key) && !variables_.count(key)) {
          std::vector<std::string> known(used_.begin(), used_.end());
          for (const auto& [k, v] : variables_) known.push_back(k);
          diag_.error(cli, "",
                      "--set " + key + ": the pipeline has no variable '" + key + "'" + did_you_mean(key, known));
        }
        continue;
      }
      std::string id = key.substr(0, dot), param = key.substr(dot + 1);
      auto it = std::find_if(nodes.begin(), nodes.end(), [&](NodeSpec* n) { return n->id == id; });
      if (it == nodes.end()) {
        std::vector<std::string> ids;
        for (NodeSpec* n : nodes) ids.push_back(n->id);
        diag_.error(cli, "", "--set " + key + ": the pipeline has no stage '" + id + "'" + did_you_mean(id, ids));
        continue;
      }
      auto& params = (*it)->params;
      auto p = std::find_if(params.begin(), params.end(), [&](const ParamSetting& s) { return s.name == param; });
      if (p == params.end()) p = params.insert(params.end(), ParamSetting{param, {}, true, false, cli, cli});
      p->text = value;
      p->scalar = true;
      p->placeholder = false;
      p->key_at = p->value_at = cli;
    }
  }

  std::string file_;
  const ReadOptions& options_;
  Diagnostics& diag_;
  PipelineDocument doc_;
  std::map<std::string, Variable> variables_;
  std::vector<std::string> expanding_;  // variables whose defaults are being substituted, outermost first
  struct Expanded {
    std::string value;
    bool placeholder = false;
  };
  std::map<std::string, Expanded> expanded_;  // defaults already substituted
  std::set<std::string> used_;
};

}  // namespace

PipelineDocument parse_pipeline(const std::string& text, const std::string& file, const ReadOptions& options,
                                Diagnostics& diagnostics) {
  return Reader(file, options, diagnostics).read(text);
}

PipelineDocument read_pipeline_file(const std::string& path, const ReadOptions& options, Diagnostics& diagnostics) {
  PipelineDocument doc;
  doc.file = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    diagnostics.error({path, 0, 0}, "", "is a folder, not a pipeline file (the shipped ones are in pipelines/)");
    return doc;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error({path, 0, 0}, "", "cannot read the pipeline file (missing or unreadable)");
    return doc;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_pipeline(text.str(), path, options, diagnostics);
}

}  // namespace vp::engine
