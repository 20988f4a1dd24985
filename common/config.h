#pragma once
// YAML config helpers, used only at the edges where config files are loaded (the core
// never reads files: docs/style.md rule 8). A bad value throws ConfigError naming the key path
// and what was expected; nothing is silently replaced by a default.
//
//   ConfigReader r(root, "mapping");            // or ConfigReader::FromFile(path)
//   opts.particles = r.Get("particles", opts.particles, Positive<int>());
//   r.RejectUnknownKeys({"particles", ...});

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nxtmap {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses YAML text or a file; a syntax error becomes a ConfigError with the line.
YAML::Node ParseYamlText(const std::string& text, const std::string& source_name);
YAML::Node LoadYamlFile(const std::string& path);

template <typename T>
struct TypeName;
template <> struct TypeName<bool> { static constexpr const char* kName = "a boolean"; };
template <> struct TypeName<int> { static constexpr const char* kName = "an integer"; };
template <> struct TypeName<long> { static constexpr const char* kName = "an integer"; };
template <> struct TypeName<unsigned> { static constexpr const char* kName = "a non-negative integer"; };
template <> struct TypeName<unsigned long> { static constexpr const char* kName = "a non-negative integer"; };
template <> struct TypeName<double> { static constexpr const char* kName = "a number"; };
template <> struct TypeName<std::string> { static constexpr const char* kName = "a string"; };

// A validator returns an empty string when the value is fine, else what is wrong
// ("must be > 0").
template <typename T>
using Validator = std::function<std::string(const T&)>;

template <typename T>
Validator<T> Positive() {
  return [](const T& v) { return v > T{} ? std::string{} : std::string("must be > 0"); };
}
template <typename T>
Validator<T> NonNegative() {
  return [](const T& v) { return v >= T{} ? std::string{} : std::string("must be >= 0"); };
}
template <typename T>
Validator<T> InRange(T lo, T hi) {
  return [lo, hi](const T& v) {
    return (v >= lo && v <= hi) ? std::string{}
                                : "must be in [" + std::to_string(lo) + ", " +
                                      std::to_string(hi) + "]";
  };
}

class ConfigReader {
 public:
  // `path` is the key path of `node` for messages ("" for the root, "mapping.sonar", ...).
  ConfigReader(YAML::Node node, std::string path, std::string source = "config");

  // The node at `key`, or a null node when absent. The node must be a map (or null).
  bool Has(const std::string& key) const;
  std::string KeyPath(const std::string& key) const;

  // Reads `key` as T when present, else returns `fallback`. Throws ConfigError
  // "config: mapping.particles: expected an integer, got 'abc' (line 4)".
  template <typename T>
  T Get(const std::string& key, const T& fallback, const Validator<T>& check = {}) const {
    if (!Has(key)) return fallback;
    return Require<T>(key, check);
  }

  // Like Get, but a missing key is an error.
  template <typename T>
  T Require(const std::string& key, const Validator<T>& check = {}) const {
    const YAML::Node value = Child(key);
    if (!value.IsDefined() || value.IsNull()) FailRequired(key, TypeName<T>::kName);
    T out{};
    if (!value.IsScalar() || !Convert(value, out)) FailExpected(key, TypeName<T>::kName, value);
    if (check) {
      const std::string why = check(out);
      if (!why.empty()) Fail(key, why + ", got " + Describe(value));
    }
    return out;
  }

  // A list of numbers of a fixed length (e.g. [x, y, theta]), or nullopt when absent.
  std::optional<std::vector<double>> GetNumbers(const std::string& key,
                                                std::size_t expected_length) const;

  // A sub-section; absent means an empty section.
  ConfigReader Section(const std::string& key) const;

  // Throws for any key not in `known`, naming it (a typo must not be silently ignored).
  void RejectUnknownKeys(std::initializer_list<const char*> known) const;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  // "is required (an integer)"; "expected an integer, got 'abc' (line 4)". Out of line: the
  // messages need not be built in every instantiation of Require.
  [[noreturn]] void FailRequired(const std::string& key, const char* type_name) const;
  [[noreturn]] void FailExpected(const std::string& key, const char* type_name,
                                 const YAML::Node& value) const;

  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node Child(const std::string& key) const;
  static std::string Describe(const YAML::Node& value);
  template <typename T>
  static bool Convert(const YAML::Node& value, T& out) {
    return YAML::convert<T>::decode(value, out);
  }

  YAML::Node node_;
  std::string path_;
  std::string source_;
};

}  // namespace nxtmap
