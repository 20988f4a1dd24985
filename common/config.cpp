#include "common/config.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace nxtmap {

namespace {

// YAML forbids a key twice in one mapping, but yaml-cpp keeps both and a lookup would take
// one of them silently: refuse, naming the key and both lines.
void RejectDuplicateKeys(const YAML::Node& node, const std::string& source_name,
                         const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      RejectDuplicateKeys(node[i], source_name, path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const std::string key_path = path.empty() ? key : path + "." + key;
    const int line = it->first.Mark().line + 1;
    if (it->first.IsScalar()) {
      auto [at, fresh] = first_line.emplace(key, line);
      if (!fresh) {
        throw ConfigError(source_name + ": line " + std::to_string(line) + ": duplicate key '" +
                          key_path + "' (first at line " + std::to_string(at->second) + ")");
      }
    }
    RejectDuplicateKeys(it->second, source_name, key_path);
  }
}

}  // namespace

YAML::Node ParseYamlText(const std::string& text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  RejectDuplicateKeys(root, source_name, "");
  return root;
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseYamlText(ss.str(), path);
}

ConfigReader::ConfigReader(YAML::Node node, std::string path, std::string source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(source_ + ": " + (path_.empty() ? std::string("top level") : path_) +
                      ": expected a mapping of keys to values (line " +
                      std::to_string(node_.Mark().line + 1) + ")");
  }
}

std::string ConfigReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

YAML::Node ConfigReader::Child(const std::string& key) const {
  if (!node_.IsDefined() || node_.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

bool ConfigReader::Has(const std::string& key) const {
  const YAML::Node n = Child(key);
  return n.IsDefined() && !n.IsNull();
}

void ConfigReader::FailRequired(const std::string& key, const char* type_name) const {
  Fail(key, "is required (" + std::string(type_name) + ")");
}

void ConfigReader::FailExpected(const std::string& key, const char* type_name,
                                const YAML::Node& value) const {
  Fail(key, "expected " + std::string(type_name) + ", got " + Describe(value));
}

std::string ConfigReader::Describe(const YAML::Node& value) {
  std::string what;
  if (value.IsScalar()) {
    what = "'" + value.Scalar() + "'";
  } else if (value.IsSequence()) {
    what = "a list";
  } else if (value.IsMap()) {
    what = "a mapping";
  } else {
    what = "nothing";
  }
  if (value.Mark().line >= 0) what += " (line " + std::to_string(value.Mark().line + 1) + ")";
  return what;
}

void ConfigReader::Fail(const std::string& key, const std::string& what) const {
  throw ConfigError(source_ + ": " + KeyPath(key) + ": " + what);
}

std::optional<std::vector<double>> ConfigReader::GetNumbers(const std::string& key,
                                                            std::size_t expected_length) const {
  if (!Has(key)) return std::nullopt;
  const YAML::Node value = Child(key);
  const std::string expected =
      "expected a list of " + std::to_string(expected_length) + " numbers";
  if (!value.IsSequence() || value.size() != expected_length) {
    Fail(key, expected + ", got " + Describe(value));
  }
  std::vector<double> out;
  for (const auto& item : value) {
    double d = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, d)) {
      Fail(key, expected + ", got " + Describe(item));
    }
    out.push_back(d);
  }
  return out;
}

ConfigReader ConfigReader::Section(const std::string& key) const {
  return ConfigReader(Child(key), KeyPath(key), source_);
}

void ConfigReader::RejectUnknownKeys(std::initializer_list<const char*> known) const {
  if (!node_.IsDefined() || node_.IsNull()) return;
  const std::set<std::string> names(known.begin(), known.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!names.count(key)) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw ConfigError(source_ + ": " + KeyPath(key) + ": unknown key (line " +
                        std::to_string(it->first.Mark().line + 1) + "); known keys: " + list);
    }
  }
}

}  // namespace nxtmap
