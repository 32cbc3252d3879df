// JSON <-> protobuf through the message descriptor, with the validation the schema's field
// options describe (idl/options.proto): unknown keys, wrong types, ranges, required keys and
// allowed words are errors naming the key by its path, e.g. "scenario.rover.payload_position_m".
#pragma once

#include <google/protobuf/message.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace rovercosim::runtime {

/// Bad input in a JSON document; what() names the key and the allowed values.
class SchemaError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Fills `message` from the JSON object `json`. Absent scalar keys take their (default_value);
/// absent sub-messages without required keys are created with their defaults. `path` prefixes
/// the key names in error messages.
void messageFromJson(const nlohmann::json& json, google::protobuf::Message& message,
                     const std::string& path);

/// Parses JSON text (with a clear error naming `path` on a syntax error) into `message`.
void messageFromJsonText(const std::string& text, google::protobuf::Message& message,
                         const std::string& path);

/// Canonical JSON of a message (present fields only, proto field names as keys).
nlohmann::json messageToJson(const google::protobuf::Message& message);

}  // namespace rovercosim::runtime
