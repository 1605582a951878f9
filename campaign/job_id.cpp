#include "campaign/job_id.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "io/checkpoint.hpp"  // xxh64

namespace isph::campaign {
namespace {

bool is_quoted(const YAML::Node& n) { return n.Tag() == "!"; }

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

bool is_null_text(const std::string& s) { return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL"; }

// The scene reader's booleans (yaml_reader.cpp).
int bool_value(const std::string& s) {
  if (s == "true" || s == "True" || s == "TRUE") return 1;
  if (s == "false" || s == "False" || s == "FALSE") return 0;
  return -1;
}

std::string scalar_form(const YAML::Node& n, bool for_people) {
  const std::string& s = n.Scalar();
  if (is_quoted(n)) return for_people ? s : json_string(s);
  if (is_null_text(s)) return "null";
  if (const int b = bool_value(s); b >= 0) return b ? "true" : "false";
  if (std::string num = canonical_number(s); !num.empty()) return num;
  return for_people ? s : json_string(s);
}

}  // namespace

std::string canonical_number(const std::string& s) {
  if (s.empty()) return "";
  // Integers exactly, whatever their size (a seed may exceed 2^53).
  {
    const char* b = s.data();
    const char* e = s.data() + s.size();
    bool neg = false;
    if (*b == '+' || *b == '-') {
      neg = *b == '-';
      ++b;
    }
    if (b != e && std::all_of(b, e, [](char c) { return c >= '0' && c <= '9'; })) {
      while (b + 1 < e && *b == '0') ++b;
      std::string digits(b, e);
      if (digits == "0") return "0";
      return (neg ? "-" : "") + digits;
    }
  }
  // Anything else the scene reader takes as a number (strtod, finite).
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return "";
  if (v == 0.0) return "0";  // and -0
  if (v == std::floor(v) && std::fabs(v) < 9.007199254740992e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
    return buf;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

std::string canonical_form(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return scalar_form(n, false);
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      bool first = true;
      for (const auto& item : n) {
        if (!first) out += ",";
        out += canonical_form(item);
        first = false;
      }
      return out + "]";
    }
    case YAML::NodeType::Map: {
      std::vector<std::pair<std::string, std::string>> items;
      for (const auto& kv : n) items.emplace_back(kv.first.Scalar(), canonical_form(kv.second));
      std::sort(items.begin(), items.end());
      std::string out = "{";
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) out += ",";
        out += json_string(items[i].first) + ":" + items[i].second;
      }
      return out + "}";
    }
  }
  return "null";
}

std::string value_text(const YAML::Node& n) {
  if (n.IsScalar()) return scalar_form(n, true);
  return canonical_form(n);
}

std::string job_id(const std::string& resolved_scene_yaml) {
  const std::string c = canonical_form(YAML::Load(resolved_scene_yaml));
  const std::uint64_t h = xxh64(c.data(), c.size(), 0);
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string(buf, 12);
}

}  // namespace isph::campaign
