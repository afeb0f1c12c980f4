// Reads a pipeline file with yaml-cpp into a PipelineDocument. Reports every problem it finds,
// with its location, and keeps going so that one run of `vpipe validate` shows them all.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "pipeline/document.hpp"
#include "pipeline/suggest.hpp"

namespace vp::engine {

namespace {

const std::regex kIdPattern(R"([A-Za-z_][A-Za-z0-9_\-]*)");

class Reader {
 public:
  Reader(std::string file, const ReadOptions& options, Diagnostics& d)
      : file_(std::move(file)), options_(options), diag_(d) {}

  PipelineDocument read(const std::string& text) {
    doc_.file = file_;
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
      doc_.source = read_node(src, NodeRole::source, 0);
    } else {
      diag_.error(at(root.Mark()), "", "no 'source:' (for example {type: io.ImageFolder, params: {dir: ${input}}})");
    }
    read_list(root["stages"], NodeRole::stage, doc_.stages, "stages");
    read_list(root["sinks"], NodeRole::sink, doc_.sinks, "sinks");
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

  void read_variables(const YAML::Node& vars) {
    if (vars && !vars.IsNull()) {
      if (!vars.IsMap()) {
        diag_.error(at(vars.Mark()), "", "'variables' must be a mapping of names to default values");
      } else {
        for (auto it = vars.begin(); it != vars.end(); ++it) {
          std::string name = it->first.Scalar();
          if (!it->second.IsScalar() && !it->second.IsNull()) {
            diag_.error(at(it->second.Mark()), "", "variable '" + name + "' must have a scalar default");
            continue;
          }
          declared_.insert(name);
          variables_[name] = it->second.IsNull() ? std::string() : it->second.Scalar();
        }
      }
    }
    for (const auto& [key, value] : options_.set) {
      if (key.find('.') == std::string::npos) variables_[key] = value;
    }
  }

  void read_list(const YAML::Node& list, NodeRole role, std::vector<NodeSpec>& out, const char* what) {
    if (!list || list.IsNull()) return;
    if (!list.IsSequence()) {
      diag_.error(at(list.Mark()), "", std::string("'") + what + "' must be a list (each entry starting with '-')");
      return;
    }
    int index = 0;
    for (const YAML::Node& n : list) {
      if (auto node = read_node(n, role, index++)) out.push_back(std::move(*node));
    }
  }

  std::optional<NodeSpec> read_node(const YAML::Node& n, NodeRole role, int index) {
    if (!n.IsMap()) {
      diag_.error(at(n.Mark()), "", "a stage must be a mapping with 'id', 'type', 'in' and 'params'");
      return std::nullopt;
    }
    NodeSpec node;
    node.role = role;
    node.at = at(n.Mark());
    switch (role) {
      case NodeRole::source:
        check_keys(n, {"type", "params", "doc"}, "source");
        node.id = "source";
        node.id_at = node.at;
        break;
      case NodeRole::stage: check_keys(n, {"id", "type", "in", "params", "doc"}, ""); break;
      case NodeRole::sink:
        check_keys(n, {"id", "type", "in", "params", "doc"}, "");
        node.id = "sink" + std::to_string(index + 1);
        node.id_at = node.at;
        break;
    }
    if (YAML::Node id = n["id"]; id) {
      node.id = scalar(id, "", "id");
      node.id_at = at(id.Mark());
      if (!std::regex_match(node.id, kIdPattern)) {
        diag_.error(node.id_at, "", "stage id '" + node.id + "' must be a name of letters, digits, '_' and '-'");
      }
    } else if (role == NodeRole::stage) {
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
      auto dot = from.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == from.size()) {
        diag_.error(w.value_at, node.label(), "input '" + w.port + "': '" + from + "' is not of the form 'stage.port'");
        continue;
      }
      w.from_node = from.substr(0, dot);
      w.from_port = from.substr(dot + 1);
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
      if (p.scalar) p.text = substitute(it->second.Scalar(), p.value_at, node.label());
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
    return substitute(n.Scalar(), at(n.Mark()), stage);
  }

  // Replaces ${name} with the variable's value and $$ with $.
  std::string substitute(const std::string& text, const SourceLocation& where, const std::string& stage) {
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
      used_.insert(name);
      if (auto v = variables_.find(name); v != variables_.end()) {
        out += v->second;
      } else if (options_.io_placeholders && (name == "input" || name == "output")) {
        out += "<" + name + ">";
      } else {
        diag_.error(where, stage, undefined_message(name));
      }
    }
    return out;
  }

  std::string undefined_message(const std::string& name) const {
    std::string msg = "undefined variable '${" + name + "}'";
    if (name == "input" || name == "output") return msg + " (pass --" + name + " DIR)";
    std::vector<std::string> known;
    for (const auto& [k, v] : variables_) known.push_back(k);
    std::string hint = did_you_mean(name, known);
    return msg + (hint.empty() ? " (define it under 'variables:' or pass --set " + name + "=VALUE)" : hint);
  }

  // Applies `--set stage.param=value` and checks that every other --set names a variable in use.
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
          if (!used_.count(key))
            diag_.warning(cli, "", "--" + key + " is given but the pipeline does not use ${" + key + "}");
        } else if (!used_.count(key) && !declared_.count(key)) {
          std::vector<std::string> known(used_.begin(), used_.end());
          known.insert(known.end(), declared_.begin(), declared_.end());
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
      if (p == params.end()) p = params.insert(params.end(), ParamSetting{param, {}, true, cli, cli});
      p->text = value;
      p->scalar = true;
      p->key_at = p->value_at = cli;
    }
  }

  std::string file_;
  const ReadOptions& options_;
  Diagnostics& diag_;
  PipelineDocument doc_;
  std::map<std::string, std::string> variables_;
  std::set<std::string> declared_;
  std::set<std::string> used_;
};

}  // namespace

PipelineDocument parse_pipeline(const std::string& text, const std::string& file, const ReadOptions& options,
                                Diagnostics& diagnostics) {
  return Reader(file, options, diagnostics).read(text);
}

PipelineDocument read_pipeline_file(const std::string& path, const ReadOptions& options, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error({path, 0, 0}, "", "cannot read the pipeline file (missing or unreadable)");
    PipelineDocument doc;
    doc.file = path;
    return doc;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_pipeline(text.str(), path, options, diagnostics);
}

}  // namespace vp::engine
