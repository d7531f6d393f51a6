#include "meander/io/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "meander/core/error.hpp"

namespace meander::io {
namespace {

// Shortest text that reads back to the same double (0.006, not 0.0060000000000000001).
std::string ShortestDouble(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string RangeText(const OptionField& f) {
  std::ostringstream os;
  if (std::holds_alternative<int*>(f.target)) {
    os << "an integer in [" << static_cast<long long>(f.min) << ", " << static_cast<long long>(f.max) << "]";
  } else if (std::holds_alternative<double*>(f.target)) {
    os << "a number in [" << ShortestDouble(f.min) << ", " << ShortestDouble(f.max) << "]";
  } else if (std::holds_alternative<bool*>(f.target)) {
    os << "true or false";
  } else if (f.choices.empty()) {
    os << "a string";
  } else {
    os << "one of";
    for (size_t i = 0; i < f.choices.size(); ++i) os << (i ? ", " : " ") << f.choices[i];
  }
  return os.str();
}

// Sets one field from a scalar text; throws InputError(file, qualified key, ...).
void SetField(const OptionField& f, const std::string& text, const std::string& file,
              const std::string& qualified_key) {
  auto fail = [&]() {
    throw InputError(file, qualified_key, "value '" + text + "' is not allowed: expected " + RangeText(f));
  };
  if (auto* p = std::get_if<int*>(&f.target)) {
    size_t pos = 0;
    long long v = 0;
    try {
      v = std::stoll(text, &pos);
    } catch (...) {
      fail();
    }
    if (pos != text.size() || v < f.min || v > f.max) fail();
    **p = static_cast<int>(v);
  } else if (auto* p = std::get_if<double*>(&f.target)) {
    size_t pos = 0;
    double v = 0;
    try {
      v = std::stod(text, &pos);
    } catch (...) {
      fail();
    }
    if (pos != text.size() || !std::isfinite(v) || v < f.min || v > f.max) fail();
    **p = v;
  } else if (auto* p = std::get_if<bool*>(&f.target)) {
    if (text == "true") **p = true;
    else if (text == "false") **p = false;
    else fail();
  } else if (auto* p = std::get_if<std::string*>(&f.target)) {
    if (!f.choices.empty()) {
      bool ok = false;
      for (const auto& c : f.choices) ok |= (c == text);
      if (!ok) fail();
    }
    **p = text;
  }
}

OptionSection* FindSection(std::vector<OptionSection>& sections, const std::string& name) {
  for (auto& s : sections)
    if (s.name == name) return &s;
  return nullptr;
}

const OptionField* FindField(const OptionSection& s, const std::string& key) {
  for (const auto& f : s.fields)
    if (f.key == key) return &f;
  return nullptr;
}

std::string SectionNames(const std::vector<OptionSection>& sections) {
  std::string s;
  for (const auto& sec : sections) s += (s.empty() ? "" : ", ") + sec.name;
  return s;
}

std::string KeyNames(const OptionSection& sec) {
  std::string s;
  for (const auto& f : sec.fields) s += (s.empty() ? "" : ", ") + f.key;
  return s;
}

}  // namespace

void ApplyConfigFile(const std::string& path, std::vector<OptionSection>& sections) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open the configuration file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw InputError(path, "", "expected a mapping of sections (" + SectionNames(sections) + ")");
  for (const auto& sec_node : root) {
    const std::string name = sec_node.first.as<std::string>();
    OptionSection* sec = FindSection(sections, name);
    if (!sec) throw InputError(path, name, "unknown section; allowed: " + SectionNames(sections));
    if (sec_node.second.IsNull()) continue;
    if (!sec_node.second.IsMap()) throw InputError(path, name, "expected a mapping of keys");
    for (const auto& kv : sec_node.second) {
      const std::string key = kv.first.as<std::string>();
      const OptionField* f = FindField(*sec, key);
      if (!f) throw InputError(path, name + "." + key, "unknown key; allowed: " + KeyNames(*sec));
      if (!kv.second.IsScalar())
        throw InputError(path, name + "." + key, "expected a single value: " + RangeText(*f));
      SetField(*f, kv.second.Scalar(), path, name + "." + key);
    }
  }
}

void ApplyConfigOverride(const std::string& assignment, std::vector<OptionSection>& sections) {
  const std::string where = "command line (--set)";
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(where, assignment, "expected section.key=value");
  const std::string name = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string value = assignment.substr(eq + 1);
  OptionSection* sec = FindSection(sections, name);
  if (!sec) throw InputError(where, name, "unknown section; allowed: " + SectionNames(sections));
  const OptionField* f = FindField(*sec, key);
  if (!f) throw InputError(where, name + "." + key, "unknown key; allowed: " + KeyNames(*sec));
  SetField(*f, value, where, name + "." + key);
}

std::string DumpConfig(const std::vector<OptionSection>& sections) {
  std::ostringstream os;
  os << "# meander effective configuration. Each key: value  # documentation [allowed]\n";
  for (const auto& sec : sections) {
    os << sec.name << ":\n";
    for (const auto& f : sec.fields) {
      os << "  " << f.key << ": ";
      if (auto* p = std::get_if<int*>(&f.target)) os << **p;
      else if (auto* p = std::get_if<double*>(&f.target)) os << ShortestDouble(**p);
      else if (auto* p = std::get_if<bool*>(&f.target)) os << (**p ? "true" : "false");
      else if (auto* p = std::get_if<std::string*>(&f.target)) os << '"' << **p << '"';
      os << "  # " << f.doc << " [" << RangeText(f) << "]\n";
    }
  }
  return os.str();
}

}  // namespace meander::io
