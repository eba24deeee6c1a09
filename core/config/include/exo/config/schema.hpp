#pragma once
// The layout of a device file, described once (docs/decisions.md D-CONFIG-4): every key,
// its type, SI unit and accepted range (ParamMeta), and which device kinds use it. From this one
// tree come the structural check of the reader, the published JSON Schema
// (assets/schema/device-config.schema.json, pinned by a test), the units of `diff` and the keys
// that `export --set` accepts.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exo/common/param.hpp"
#include "exo/config/device_config.hpp"

namespace exo::config {

enum class FieldType { Object, Array, Real, Integer, String };

/// How a string is checked: free text is not allowed in device files.
enum class StringRule { Enum, Semver, Identifier, Hex };

/// Device kinds as a bit mask.
enum KindMask : unsigned {
  kSemiActive = 1u,
  kPassivePulley = 2u,
  kPassiveSpringCam = 4u,
  kPassive = 6u,
  kAllKinds = 7u
};
unsigned kindBit(DeviceKind kind);

struct FieldNode {
  std::string key;
  FieldType type = FieldType::Object;
  std::string description;
  unsigned kinds = kAllKinds;  ///< device kinds whose files carry this field
  bool optional = false;       ///< may be absent even for those kinds
  bool settable = false;       ///< an input that `exostudio-cli export --set` may change
  ParamMeta param;             ///< Real and Integer: label, SI/display unit, min, max, default
  StringRule rule = StringRule::Identifier;
  std::vector<std::string> enum_values;  ///< StringRule::Enum
  std::size_t hex_length = 0;            ///< StringRule::Hex: number of hex digits
  std::vector<FieldNode> children;       ///< Object: members; Array: children[0] is the item
  std::size_t min_items = 0, max_items = 0;
};

/// The whole file: {"body", "format", "sha256", "signature"}.
const FieldNode& fileLayout();
/// The body of the current format version.
const FieldNode& bodyLayout();

/// The field at a dotted path below the body ("limits.max_assist_torque_Nm"; array items are
/// addressed without an index: "levels.peak_torque_Nm"), or nullptr.
const FieldNode* findBodyField(const std::string& path);

/// Every problem of `body` (a current-version body) against bodyLayout(), each naming the path,
/// the value and what is accepted. Empty = structurally valid. Never throws.
std::vector<std::string> validateBodyStructure(const nlohmann::json& body);

/// The JSON Schema (draft 2020-12) generated from fileLayout().
nlohmann::json generateJsonSchema();

/// Every dotted leaf path of the layout for `kind` (arrays without index), sorted.
std::vector<std::string> layoutLeafPaths(unsigned kind_mask);

}  // namespace exo::config
