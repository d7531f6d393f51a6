#include "plan_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "meander/core/error.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/plan_validation.hpp"

namespace meander::world::internal {
namespace {

std::string Range(double lo, double hi) {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "]";
  return s.str();
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& k : v) s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    std::ostringstream s;
    s << "malformed YAML at line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << ": " << e.msg;
    throw InputError(path, "", s.str());
  }
  if (!doc.IsMap()) throw InputError(path, "", "expected a YAML mapping of keys (image:, resolution:, ... or rooms:)");
  return doc;
}

StrictMap::StrictMap(const YAML::Node& node, std::string file, std::string prefix, std::vector<std::string> allowed)
    : node_(node), file_(std::move(file)), prefix_(std::move(prefix)), allowed_(std::move(allowed)) {
  if (!node_.IsMap()) throw InputError(file_, prefix_, "expected a mapping of keys (" + Join(allowed_) + ")");
  // A typo is reported as itself, before the key it misspells is reported missing.
  RejectUnknownKeys();
}

bool StrictMap::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node StrictMap::Require(const std::string& key) {
  taken_.insert(key);
  YAML::Node n = node_[key];
  if (!n || n.IsNull()) throw InputError(file_, Field(key), "missing required key");
  return n;
}

double ReadNumber(const YAML::Node& n, const std::string& file, const std::string& field, double lo, double hi) {
  if (!n.IsScalar()) throw InputError(file, field, "expected a number in " + Range(lo, hi));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "'" + n.Scalar() + "' is not a number; allowed " + Range(lo, hi));
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << v << " is out of range; allowed " << Range(lo, hi);
    throw InputError(file, field, s.str());
  }
  return v;
}

double StrictMap::Double(const std::string& key, double lo, double hi) {
  return ReadNumber(Require(key), file_, Field(key), lo, hi);
}

std::optional<double> StrictMap::OptDouble(const std::string& key, double lo, double hi) {
  if (!Has(key)) return std::nullopt;
  return Double(key, lo, hi);
}

std::string StrictMap::String(const std::string& key) {
  YAML::Node n = Require(key);
  if (!n.IsScalar()) throw InputError(file_, Field(key), "expected a string");
  return n.Scalar();
}

std::optional<std::string> StrictMap::OptString(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  return String(key);
}

std::optional<bool> StrictMap::OptBool01(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  YAML::Node n = Require(key);
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "0" || s == "false" || s == "False" || s == "FALSE") return false;
  if (s == "1" || s == "true" || s == "True" || s == "TRUE") return true;
  throw InputError(file_, Field(key), "'" + s + "' is not a flag; allowed 0, 1, true, false");
}

std::optional<uint64_t> StrictMap::OptUint64(const std::string& key) {
  if (!Has(key)) return std::nullopt;
  YAML::Node n = Require(key);
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s.empty() || s.size() > 19 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw InputError(file_, Field(key), "'" + s + "' is not a whole number; allowed [0, 9999999999999999999]");
  return std::stoull(s);
}

std::vector<double> StrictMap::Numbers(const std::string& key, size_t count, double lo, double hi) {
  YAML::Node n = Require(key);
  if (!n.IsSequence() || n.size() != count) {
    std::ostringstream s;
    s << "expected a list of " << count << " numbers";
    if (n.IsSequence()) s << ", got " << n.size() << " values";
    throw InputError(file_, Field(key), s.str());
  }
  std::vector<double> v;
  for (size_t i = 0; i < count; ++i)
    v.push_back(ReadNumber(n[i], file_, Field(key) + "[" + std::to_string(i) + "]", lo, hi));
  return v;
}

YAML::Node StrictMap::Node(const std::string& key) { return Require(key); }

void StrictMap::RejectUnknownKeys() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end())
      throw InputError(file_, Field(key), "unknown key; allowed keys: " + Join(allowed_));
  }
}

std::vector<Eigen::Vector2d> ReadPolygon(const YAML::Node& n, const std::string& file, const std::string& field) {
  if (!n.IsSequence() || n.size() < 3) throw InputError(file, field, "expected a list of at least 3 points [x, y]");
  std::vector<Eigen::Vector2d> poly;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) throw InputError(file, f, "expected a point [x, y]");
    poly.emplace_back(ReadNumber(n[i][0], file, f, -1e4, 1e4), ReadNumber(n[i][1], file, f, -1e4, 1e4));
  }
  if (PolygonArea(poly) <= 0.0) throw InputError(file, field, "the polygon has zero area");
  return poly;
}

std::vector<Eigen::Vector2d> ReadRect(const YAML::Node& n, const std::string& file, const std::string& field) {
  if (!n.IsSequence() || n.size() != 4) throw InputError(file, field, "expected [x_min, y_min, x_max, y_max]");
  double v[4];
  for (size_t i = 0; i < 4; ++i) v[i] = ReadNumber(n[i], file, field + "[" + std::to_string(i) + "]", -1e4, 1e4);
  if (!(v[0] < v[2]) || !(v[1] < v[3]))
    throw InputError(file, field, "expected x_min < x_max and y_min < y_max in [x_min, y_min, x_max, y_max]");
  return RectanglePolygon({v[0], v[1]}, {v[2], v[3]});
}

const std::vector<std::string>& ExtensionKeys() {
  static const std::vector<std::string> keys = {"name", "wall_height", "texture", "furniture", "dock"};
  return keys;
}

namespace {

FurnitureItem ReadFurnitureItem(const YAML::Node& n, const std::string& file, const std::string& field,
                                double wall_height) {
  StrictMap m(n, file, field, {"name", "rect", "polygon", "z", "legs"});
  FurnitureItem item;
  item.name = m.String("name");
  if (m.Has("rect") == m.Has("polygon"))
    throw InputError(file, field, "give exactly one of rect: [x_min, y_min, x_max, y_max] or polygon: [[x, y], ...]");
  item.polygon = m.Has("rect") ? ReadRect(m.Node("rect"), file, m.Field("rect"))
                               : ReadPolygon(m.Node("polygon"), file, m.Field("polygon"));
  const std::vector<double> z = m.Numbers("z", 2, 0.0, wall_height);
  if (!(z[0] < z[1])) throw InputError(file, m.Field("z"), "expected [z_min, z_max] with z_min < z_max");
  item.z_min = z[0];
  item.z_max = z[1];
  if (m.Has("legs")) {
    StrictMap legs(m.Node("legs"), file, m.Field("legs"), {"size", "inset"});
    TableLegs l;
    l.size = legs.OptDouble("size", 0.01, 0.3).value_or(l.size);
    l.inset = legs.OptDouble("inset", 0.0, 0.5).value_or(l.inset);
    legs.RejectUnknownKeys();
    if (item.z_min < 0.05)
      throw InputError(file, m.Field("z"), "an item with legs needs its top above the floor: z_min in [0.05, z_max)");
    Eigen::Vector2d lo = item.polygon.front(), hi = lo;
    for (const auto& p : item.polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (2 * (l.inset + l.size) > std::min(hi.x() - lo.x(), hi.y() - lo.y()))
      throw InputError(file, m.Field("legs"), "legs (size + inset, twice) do not fit inside the top");
    item.legs = l;
  }
  m.RejectUnknownKeys();
  return item;
}

}  // namespace

PlanExtensions ReadExtensions(StrictMap& map, double default_wall_height) {
  PlanExtensions ext;
  ext.wall_height = default_wall_height;
  const std::string& file = map.file();
  ext.name = map.OptString("name");
  ext.wall_height = map.OptDouble("wall_height", 0.2, 50.0).value_or(ext.wall_height);
  if (map.Has("texture")) {
    StrictMap t(map.Node("texture"), file, "texture", {"seed", "kind", "scale", "contrast"});
    ext.texture.seed = t.OptUint64("seed").value_or(ext.texture.seed);
    if (auto kind = t.OptString("kind")) {
      if (*kind != "pink" && *kind != "uniform")
        throw InputError(file, "texture.kind", "'" + *kind + "' is not a texture kind; allowed: pink, uniform");
      ext.texture.kind = *kind;
    }
    ext.texture.scale = t.OptDouble("scale", 0.01, 100.0).value_or(ext.texture.scale);
    ext.texture.contrast = t.OptDouble("contrast", 0.0, 10.0).value_or(ext.texture.contrast);
    t.RejectUnknownKeys();
  }
  if (map.Has("furniture")) {
    YAML::Node f = map.Node("furniture");
    if (!f.IsSequence()) throw InputError(file, "furniture", "expected a list of items (- name: ..., rect: ..., z: ...)");
    for (size_t i = 0; i < f.size(); ++i)
      ext.furniture.push_back(ReadFurnitureItem(f[i], file, "furniture[" + std::to_string(i) + "]", ext.wall_height));
  }
  if (map.Has("dock")) {
    const std::vector<double> d = map.Numbers("dock", 3, -1e4, 1e4);
    if (std::abs(d[2]) > 2 * M_PI + 1e-9)
      throw InputError(file, "dock[2]", "heading out of range; allowed [-6.2832, 6.2832] rad");
    ext.dock = Pose2(d[0], d[1], WrapAngle(d[2]));
  }
  return ext;
}

void ApplyExtensions(FloorPlan& plan, PlanExtensions ext, const std::string& file, double dock_clearance,
                     double robot_height) {
  if (ext.name) plan.name = *ext.name;
  plan.wall_height = ext.wall_height;
  plan.texture = ext.texture;
  const GridGeometry& g = plan.grid;
  for (size_t i = 0; i < ext.furniture.size(); ++i) {
    for (const auto& p : ext.furniture[i].polygon) {
      if (p.x() < g.origin_x || p.y() < g.origin_y || p.x() > g.x_max() || p.y() > g.y_max()) {
        std::ostringstream s;
        s << "'" << ext.furniture[i].name << "' has a corner (" << p.x() << ", " << p.y()
          << ") off the map; allowed x in [" << g.origin_x << ", " << g.x_max() << "], y in [" << g.origin_y << ", "
          << g.y_max() << "]";
        throw InputError(file, "furniture[" + std::to_string(i) + "]", s.str());
      }
    }
    for (FurniturePiece& piece : ExpandFurniture(ext.furniture[i])) plan.furniture.push_back(std::move(piece));
  }
  RebuildSpans(plan);
  if (ext.dock) {
    PlanValidationOptions v;
    v.dock_clearance = dock_clearance;
    v.robot_height = robot_height;
    ValidateDock(plan, *ext.dock, file, v);
    plan.dock = ext.dock;
  }
}

}  // namespace meander::world::internal
