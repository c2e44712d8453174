#include "yaml_fields.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace nmr_deliberation::yaml_fields {

std::string Where(const std::string& source, const YAML::Node& node) {
  // A missing key yields an invalid node, which has no position.
  if (!node.IsDefined()) {
    return source;
  }
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) {
    return source;
  }
  return source + ":" + std::to_string(mark.line + 1);
}

Unexpected FieldError(const std::string& source, const YAML::Node& node,
                      std::string_view field, std::string_view what) {
  return Unexpected(ErrorCode::kSemantic, Where(source, node) + ": " +
                                              std::string(field) + ": " +
                                              std::string(what));
}

Expected<YAML::Node> ParseDocument(const std::string& text,
                                   const std::string& source) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) {
      return Unexpected(ErrorCode::kSyntax,
                        source + ": expected a YAML mapping at the top level");
    }
    return root;
  } catch (const YAML::Exception& e) {
    return Unexpected(
        ErrorCode::kSyntax,
        source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Expected<YAML::Node> LoadDocument(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return Unexpected(ErrorCode::kIo, path + ": cannot open file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseDocument(text.str(), path);
}

Expected<void> CheckKeys(const std::string& source, const YAML::Node& map,
                         std::string_view field,
                         std::initializer_list<std::string_view> allowed) {
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (std::string_view name : allowed) {
      known = known || key == name;
    }
    if (!known) {
      std::string list;
      for (std::string_view name : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(name);
      }
      const std::string where =
          field.empty() ? key : std::string(field) + "." + key;
      return FieldError(source, entry.first, where,
                        "unknown key (expected one of: " + list + ")");
    }
  }
  return {};
}

Expected<double> ReadNumber(const std::string& source, const YAML::Node& node,
                            std::string_view field) {
  if (!node.IsDefined() || node.IsNull()) {
    return FieldError(source, node, field, "missing number");
  }
  if (!node.IsScalar()) {
    return FieldError(source, node, field, "expected a number");
  }
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) {
      return FieldError(source, node, field, "expected a finite number");
    }
    return value;
  } catch (const YAML::Exception&) {
    return FieldError(source, node, field,
                      "expected a number, got '" + node.Scalar() + "'");
  }
}

Expected<std::string> ReadString(const std::string& source,
                                 const YAML::Node& node,
                                 std::string_view field) {
  if (!node.IsDefined() || node.IsNull()) {
    return FieldError(source, node, field, "missing string");
  }
  if (!node.IsScalar()) {
    return FieldError(source, node, field, "expected a string");
  }
  return node.Scalar();
}

Expected<double> RequiredNumber(const std::string& source,
                                const YAML::Node& map, const std::string& key,
                                std::string_view field) {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    return FieldError(source, map, field, "missing number");
  }
  return ReadNumber(source, node, field);
}

Expected<std::string> RequiredString(const std::string& source,
                                     const YAML::Node& map,
                                     const std::string& key,
                                     std::string_view field) {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    return FieldError(source, map, field, "missing string");
  }
  return ReadString(source, node, field);
}

bool IsAtom(std::string_view text) {
  if (text.empty() || text[0] < 'a' || text[0] > 'z') {
    return false;
  }
  for (char c : text) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) {
      return false;
    }
  }
  return true;
}

}  // namespace nmr_deliberation::yaml_fields
