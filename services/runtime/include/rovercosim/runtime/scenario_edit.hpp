// Editing a scenario before it runs: the keys that name files, resolved against the scenario's
// folder, and a dotted key set to a value (`run --set`, `sweep --param`, the study suite's
// variants). The schema check (setupFromScenarioJson) runs on the result.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace google::protobuf {
class Message;
}

namespace rovercosim::runtime {

/// The scenario keys that hold file names, dotted: the one list of them. A relative name is
/// relative to the scenario file's folder; every reader of a scenario resolves them with
/// resolveFileKeys before anything else sees the scenario.
inline constexpr std::array<std::string_view, 4> kScenarioFileKeys = {"soil.file", "terrain.table.file",
                                                                      "terrain.scm.load_state", "terrain.scm.save_state"};

/// `file` made absolute against `base_dir` and normalised; an absolute `file` as it is.
std::string absoluteFileName(const std::string& file, const std::string& base_dir);

/// Makes the relative file names of a scenario JSON object (kScenarioFileKeys) absolute against
/// `base_dir`. A key that is absent, empty or not a string is left alone (the schema check says
/// what is wrong with it).
void resolveFileKeys(nlohmann::json& scenario, const std::string& base_dir);
/// The same on a parsed scenario message (idl/scenario.proto); a key not set stays unset.
void resolveFileKeys(google::protobuf::Message& scenario, const std::string& base_dir);

/// Sets a dotted key ("rover.payload_position_m", "controller.schedule.0.torque_Nm") in a scenario
/// JSON object; numeric segments index arrays. Missing objects are created (the schema check
/// that follows rejects unknown keys). Throws std::invalid_argument naming `option` and the key
/// when a segment crosses a non-object or an array index is out of range.
void setDottedKey(nlohmann::json& scenario, const std::string& key, const nlohmann::json& value,
                  const std::string& option = "--param");

/// A scenario file as JSON to edit and save elsewhere: its file keys made absolute. Throws
/// std::invalid_argument (SchemaError for malformed JSON) naming the file.
nlohmann::json loadScenarioForEditing(const std::string& path);

}  // namespace rovercosim::runtime
