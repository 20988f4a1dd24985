// The world file: YAML, metres, radians, origin at the lower-left (common/world/README.md).
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/config.h"
#include "common/world/geometry.h"
#include "common/world/world_file.h"

namespace nxtmap::world {
namespace {

constexpr std::size_t kMinPolygonVertices = 3;

// Builds the error messages of one source; every one names a key path and a line.
class WorldParser {
 public:
  explicit WorldParser(std::string source) : source_(std::move(source)) {}

  World Parse(const YAML::Node& root) const {
    if (!root.IsDefined() || root.IsNull()) {
      throw ConfigError(source_ + ": empty world file (expected name, size, start, obstacles)");
    }
    ConfigReader r(root, "", source_);
    r.RejectUnknownKeys({"name", "size", "walls", "start", "obstacles"});
    World w;
    w.name = r.Get<std::string>("name", std::string{});
    const auto size = r.GetNumbers("size", 2);
    if (!size) r.Fail("size", "is required ([width, height] in metres)");
    w.width_m = (*size)[0];
    w.height_m = (*size)[1];
    if (!(w.width_m > 0.0) || !(w.height_m > 0.0) || !std::isfinite(w.width_m) ||
        !std::isfinite(w.height_m)) {
      Fail(root["size"], "size", "width and height must be finite and > 0");
    }
    w.walls = r.Get<bool>("walls", true);
    const auto start = r.GetNumbers("start", 3);
    if (start) {
      const double x = (*start)[0], y = (*start)[1], theta = (*start)[2];
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(theta)) {
        Fail(root["start"], "start", "x, y and theta must be finite");
      }
      if (x <= 0.0 || y <= 0.0 || x >= w.width_m || y >= w.height_m) {
        Fail(root["start"], "start", "the start position must lie inside the area");
      }
      w.start = MakePose(x, y, theta);
    } else {
      w.start = MakePose(w.width_m / 2.0, w.height_m / 2.0, 0.0);  // seed: the centre
    }
    const YAML::Node obstacles = root["obstacles"];
    if (obstacles.IsDefined() && !obstacles.IsNull()) {
      if (!obstacles.IsSequence()) Fail(obstacles, "obstacles", "expected a list of obstacles");
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        w.obstacles.push_back(ParseObstacle(obstacles[i], "obstacles[" + std::to_string(i) + "]"));
      }
    }
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      World one;
      one.obstacles = {w.obstacles[i]};
      if (PointInsideObstacle(one, w.start.Position())) {
        Fail(root["start"], "start",
             "the start position lies inside obstacles[" + std::to_string(i) + "]");
      }
    }
    return w;
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& what) const {
    std::string msg = source_ + ": " + path + ": " + what;
    if (node.Mark().line >= 0) msg += " (line " + std::to_string(node.Mark().line + 1) + ")";
    throw ConfigError(msg);
  }

  static std::string Describe(const YAML::Node& node) {
    if (node.IsSequence()) return "a list of " + std::to_string(node.size());
    if (node.IsMap()) return "a mapping";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    return "nothing";
  }

  std::vector<double> Numbers(const YAML::Node& node, const std::string& path, std::size_t n,
                              const std::string& layout) const {
    const std::string expected =
        "expected " + std::to_string(n) + " numbers " + layout + ", got ";
    if (!node.IsSequence() || node.size() != n) Fail(node, path, expected + Describe(node));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0.0;
      if (!node[i].IsScalar() || !YAML::convert<double>::decode(node[i], v) || !std::isfinite(v)) {
        Fail(node[i], path, expected + Describe(node[i]) + " at position " + std::to_string(i));
      }
      out.push_back(v);
    }
    return out;
  }

  Vec2 Point(const YAML::Node& node, const std::string& path) const {
    const auto v = Numbers(node, path, 2, "[x, y]");
    return {v[0], v[1]};
  }

  Material ParseMaterial(const YAML::Node& node, const std::string& path) const {
    const std::string s = node.IsScalar() ? node.Scalar() : std::string{};
    if (s == "normal") return Material::kNormal;
    if (s == "smooth") return Material::kSmooth;
    if (s == "soft") return Material::kSoft;
    Fail(node, path, "expected normal, smooth or soft, got " + Describe(node));
  }

  Obstacle ParseObstacle(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) {
      Fail(node, path, "expected a mapping such as {box: [x, y, width, height]}, got " +
                           Describe(node));
    }
    Obstacle o;
    bool have_shape = false;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      const YAML::Node value = it->second;
      const std::string sub = path + "." + key;
      if (key == "material") {
        o.material = ParseMaterial(value, sub);
        continue;
      }
      if (key != "box" && key != "circle" && key != "polygon" && key != "segment") {
        Fail(it->first, path,
             "unknown key '" + key + "'; expected one of box, circle, polygon, segment, material");
      }
      if (have_shape) Fail(it->first, path, "more than one shape ('" + key + "')");
      have_shape = true;
      if (key == "box") {
        const auto v = Numbers(value, sub, 4, "[x, y, width, height]");
        if (!(v[2] > 0.0) || !(v[3] > 0.0)) Fail(value, sub, "width and height must be > 0");
        o.shape = Box{{v[0], v[1]}, v[2], v[3]};
      } else if (key == "circle") {
        const auto v = Numbers(value, sub, 3, "[x, y, radius]");
        if (!(v[2] > 0.0)) Fail(value, sub, "radius must be > 0");
        o.shape = Circle{{v[0], v[1]}, v[2]};
      } else if (key == "polygon") {
        if (!value.IsSequence() || value.size() < kMinPolygonVertices) {
          Fail(value, sub, "expected a list of at least 3 points [x, y], got " + Describe(value));
        }
        Polygon p;
        for (std::size_t i = 0; i < value.size(); ++i) {
          p.vertices.push_back(Point(value[i], sub + "[" + std::to_string(i) + "]"));
        }
        double twice_area = 0.0;
        for (std::size_t i = 0; i < p.vertices.size(); ++i) {
          twice_area += Cross(p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]);
        }
        if (std::abs(twice_area) < 1e-12) Fail(value, sub, "the polygon has no area");
        o.shape = std::move(p);
      } else {
        if (!value.IsSequence() || value.size() != 2) {
          Fail(value, sub, "expected 2 points [[x, y], [x, y]], got " + Describe(value));
        }
        const Segment s{Point(value[0], sub + "[0]"), Point(value[1], sub + "[1]")};
        if (Distance(s.a, s.b) < 1e-9) Fail(value, sub, "the two ends must differ");
        o.shape = s;
      }
    }
    if (!have_shape) Fail(node, path, "no shape: expected one of box, circle, polygon, segment");
    return o;
  }

  std::string source_;
};

}  // namespace

Result<World> ParseWorld(const std::string& text, const std::string& source_name) {
  try {
    const YAML::Node root = ParseYamlText(text, source_name);
    return WorldParser(source_name).Parse(root);
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  } catch (const YAML::Exception& e) {
    return MakeError(ErrorCode::kInvalidArgument,
                     source_name + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Result<World> LoadWorldFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, path + ": cannot open world file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseWorld(ss.str(), path);
}

}  // namespace nxtmap::world
