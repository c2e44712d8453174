// Reading typed, validated fields from YAML documents, with error messages
// that name the file, the line and the field. Internal to nmr_contract and
// the libraries that read YAML through it (the simulator's configuration).
#ifndef NMR_DELIBERATION_SRC_CONTRACT_YAML_FIELDS_H_
#define NMR_DELIBERATION_SRC_CONTRACT_YAML_FIELDS_H_

#include <initializer_list>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::yaml_fields {

// "FILE:LINE" for a node (1-based line), or "FILE" when the node has no mark.
std::string Where(const std::string& source, const YAML::Node& node);

// An error "FILE:LINE: FIELD: WHAT".
Unexpected FieldError(const std::string& source, const YAML::Node& node,
                      std::string_view field, std::string_view what);

// Parses a whole document; a syntax error names the file and line.
Expected<YAML::Node> ParseDocument(const std::string& text,
                                   const std::string& source);

// Reads a file and parses it; a missing file is a kIo error naming it.
Expected<YAML::Node> LoadDocument(const std::string& path);

// Fails when `map` holds a key outside `allowed`, naming the first one.
Expected<void> CheckKeys(const std::string& source, const YAML::Node& map,
                         std::string_view field,
                         std::initializer_list<std::string_view> allowed);

// A finite number (integers are accepted).
Expected<double> ReadNumber(const std::string& source, const YAML::Node& node,
                            std::string_view field);

// A scalar string.
Expected<std::string> ReadString(const std::string& source,
                                 const YAML::Node& node,
                                 std::string_view field);

// The number or string under `key` of `map`; a missing key is reported at
// the line of `map`.
Expected<double> RequiredNumber(const std::string& source,
                                const YAML::Node& map, const std::string& key,
                                std::string_view field);
Expected<std::string> RequiredString(const std::string& source,
                                     const YAML::Node& map,
                                     const std::string& key,
                                     std::string_view field);

// True for a lower-case Prolog atom: [a-z][a-z0-9_]*.
bool IsAtom(std::string_view text);

}  // namespace nmr_deliberation::yaml_fields

#endif  // NMR_DELIBERATION_SRC_CONTRACT_YAML_FIELDS_H_
