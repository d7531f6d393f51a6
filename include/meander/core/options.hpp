#pragma once
// Options reflection: every stage's options struct lists its fields once, in a member template
//
//   template <class V> void Visit(V& v) {
//     v("num_particles", num_particles, 1, 100000, "particles in the cloud (paper §3)");
//     v("k_odo", k_odo, 0.0, 1.0, "odometry noise gain (§3.2)");
//     v("regime", regime, {"forward", "backward", "superposition"}, "landmark choice (§8.2)");
//     v("low_pass", low_pass, "Gaussian low-pass on the views (§5.5)");
//   }
//
// and this header turns that into a list of typed field references, from which the io module
// reads YAML strictly, applies --set overrides and dumps the effective configuration. The
// algorithms never read configuration themselves.

#include <string>
#include <variant>
#include <vector>

namespace meander {

struct OptionField {
  std::string key;
  std::variant<int*, double*, bool*, std::string*> target;
  double min = 0.0, max = 0.0;        // inclusive range for int and double
  std::vector<std::string> choices;   // allowed values for strings; empty = any string
  std::string doc;
};

class OptionCollector {
 public:
  void operator()(const char* key, int& v, int lo, int hi, const char* doc) {
    fields_.push_back({key, &v, double(lo), double(hi), {}, doc});
  }
  void operator()(const char* key, double& v, double lo, double hi, const char* doc) {
    fields_.push_back({key, &v, lo, hi, {}, doc});
  }
  void operator()(const char* key, bool& v, const char* doc) { fields_.push_back({key, &v, 0, 1, {}, doc}); }
  void operator()(const char* key, std::string& v, std::vector<std::string> choices, const char* doc) {
    fields_.push_back({key, &v, 0, 0, std::move(choices), doc});
  }
  std::vector<OptionField>& fields() { return fields_; }

 private:
  std::vector<OptionField> fields_;
};

template <class Options>
std::vector<OptionField> CollectOptionFields(Options& options) {
  OptionCollector c;
  options.Visit(c);
  return std::move(c.fields());
}

// A named group of fields: one module's options under one YAML key ("filter", "renderer", ...).
struct OptionSection {
  std::string name;
  std::vector<OptionField> fields;
};

template <class Options>
OptionSection MakeOptionSection(std::string name, Options& options) {
  return {std::move(name), CollectOptionFields(options)};
}

}  // namespace meander
