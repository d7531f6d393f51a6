#pragma once
// Internal to the world module: strict reading of plan YAML (every key known, typed, in range),
// and the extension keys shared by ROS map YAMLs and our vector plans (DESIGN.md §4).
// yaml-cpp stays behind this header; the public headers never show YAML types.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "meander/world/floor_plan.hpp"
#include "meander/world/furniture.hpp"

namespace meander::world::internal {

// Parses a whole YAML file; InputError on a missing file, malformed YAML or a non-mapping top.
YAML::Node LoadYamlFile(const std::string& path);

// A YAML mapping read strictly: each key taken at most once, unknown keys rejected with the list
// of allowed ones. Field names in messages are prefixed ("furniture[2].z").
class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string file, std::string prefix, std::vector<std::string> allowed);

  bool Has(const std::string& key) const;
  // Required values; InputError naming file and field when missing, of the wrong type or out of range.
  double Double(const std::string& key, double lo, double hi);
  std::optional<double> OptDouble(const std::string& key, double lo, double hi);
  std::string String(const std::string& key);
  std::optional<std::string> OptString(const std::string& key);
  std::optional<bool> OptBool01(const std::string& key);  // true/false or 0/1 (nav2's negate)
  std::optional<uint64_t> OptUint64(const std::string& key);
  // A sequence of exactly n numbers (each in [lo, hi]).
  std::vector<double> Numbers(const std::string& key, size_t n, double lo, double hi);
  // A mapping or sequence node, to read further by the caller (marks the key used).
  YAML::Node Node(const std::string& key);
  // Throws on the first key that was never taken.
  void RejectUnknownKeys() const;

  std::string Field(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  YAML::Node Require(const std::string& key);
  YAML::Node node_;
  std::string file_, prefix_;
  std::vector<std::string> allowed_;
  std::set<std::string> taken_;
};

// Reads a number from a scalar node; InputError(file, field, ...) otherwise.
double ReadNumber(const YAML::Node& n, const std::string& file, const std::string& field, double lo, double hi);
// [[x, y], ...] with at least 3 points.
std::vector<Eigen::Vector2d> ReadPolygon(const YAML::Node& n, const std::string& file, const std::string& field);
// [x0, y0, x1, y1] with x0 < x1, y0 < y1, as a polygon.
std::vector<Eigen::Vector2d> ReadRect(const YAML::Node& n, const std::string& file, const std::string& field);

// The extension keys, read after the caller has taken its own keys from `map`.
struct PlanExtensions {
  std::optional<std::string> name;
  double wall_height = 2.5;  // [m] DESIGN.md §4 default
  TextureSpec texture;
  std::vector<FurnitureItem> furniture;
  std::optional<Pose2> dock;
};
// The keys PlanExtensions reads (for the allowed-keys list of each format).
const std::vector<std::string>& ExtensionKeys();
// default_wall_height applies when the file has no wall_height key.
PlanExtensions ReadExtensions(StrictMap& map, double default_wall_height);

// Applies extensions to a plan whose cells are set: wall height, texture, furniture rasterised into
// spans (each piece must lie inside the grid), dock checked (inside the map, free of obstacles below
// the robot's height within `dock_clearance`). Throws InputError(file, ...). Callers check for free
// space themselves (the field to blame differs by format).
void ApplyExtensions(FloorPlan& plan, PlanExtensions ext, const std::string& file, double dock_clearance,
                     double robot_height);

}  // namespace meander::world::internal
