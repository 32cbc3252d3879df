#include "rovercosim/runtime/scenario_json.hpp"

#include <google/protobuf/descriptor.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "options.pb.h"

namespace rovercosim::runtime {
namespace {

namespace pb = google::protobuf;

std::string typeName(const nlohmann::json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "boolean";
  if (j.is_number()) return "number";
  if (j.is_string()) return "string";
  if (j.is_array()) return "array";
  return "object";
}

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw SchemaError(key + ": " + what);
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Allowed range of a field as text, e.g. "(0, 0.01] s".
std::string rangeText(const pb::FieldDescriptor* f) {
  const auto& o = f->options();
  std::string text;
  text += o.GetExtension(schema::min_exclusive) ? "(" : "[";
  text += o.HasExtension(schema::min) ? fmt(o.GetExtension(schema::min)) : "-inf";
  text += ", ";
  text += o.HasExtension(schema::max) ? fmt(o.GetExtension(schema::max)) : "inf";
  text += o.GetExtension(schema::max_exclusive) ? ")" : "]";
  if (o.HasExtension(schema::unit)) text += " " + o.GetExtension(schema::unit);
  return text;
}

void checkRange(const pb::FieldDescriptor* f, double v, const std::string& key) {
  const auto& o = f->options();
  bool ok = std::isfinite(v);
  if (o.HasExtension(schema::min)) {
    const double lo = o.GetExtension(schema::min);
    ok = ok && (o.GetExtension(schema::min_exclusive) ? v > lo : v >= lo);
  }
  if (o.HasExtension(schema::max)) {
    const double hi = o.GetExtension(schema::max);
    ok = ok && (o.GetExtension(schema::max_exclusive) ? v < hi : v <= hi);
  }
  if (!ok) fail(key, fmt(v) + " is outside the allowed range " + rangeText(f));
}

std::vector<std::string> choicesOf(const pb::FieldDescriptor* f) {
  std::vector<std::string> out;
  std::stringstream s(f->options().GetExtension(schema::choices));
  for (std::string w; std::getline(s, w, '|');) out.push_back(w);
  return out;
}

bool hasRequiredField(const pb::Descriptor* d) {
  for (int i = 0; i < d->field_count(); ++i) {
    if (d->field(i)->options().GetExtension(schema::required)) return true;
  }
  return false;
}

double numberOf(const nlohmann::json& j, const pb::FieldDescriptor* f, const std::string& key) {
  if (!j.is_number()) fail(key, "expected a number, got " + typeName(j));
  const double v = j.get<double>();
  const auto t = f->cpp_type();
  const bool integral = t == pb::FieldDescriptor::CPPTYPE_INT32 || t == pb::FieldDescriptor::CPPTYPE_INT64 ||
                        t == pb::FieldDescriptor::CPPTYPE_UINT32 || t == pb::FieldDescriptor::CPPTYPE_UINT64;
  if (integral && v != std::floor(v)) fail(key, "expected a whole number, got " + fmt(v));
  checkRange(f, v, key);
  return v;
}

void setScalar(const nlohmann::json& j, pb::Message& m, const pb::FieldDescriptor* f,
               const std::string& key) {
  const pb::Reflection* r = m.GetReflection();
  const bool rep = f->is_repeated();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: {
      const double v = numberOf(j, f, key);
      rep ? r->AddDouble(&m, f, v) : r->SetDouble(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_FLOAT: {
      const auto v = static_cast<float>(numberOf(j, f, key));
      rep ? r->AddFloat(&m, f, v) : r->SetFloat(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_INT32: {
      const auto v = static_cast<std::int32_t>(numberOf(j, f, key));
      rep ? r->AddInt32(&m, f, v) : r->SetInt32(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_INT64: {
      const auto v = static_cast<std::int64_t>(numberOf(j, f, key));
      rep ? r->AddInt64(&m, f, v) : r->SetInt64(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_UINT32: {
      const auto v = static_cast<std::uint32_t>(numberOf(j, f, key));
      rep ? r->AddUInt32(&m, f, v) : r->SetUInt32(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_UINT64: {
      const auto v = static_cast<std::uint64_t>(numberOf(j, f, key));
      rep ? r->AddUInt64(&m, f, v) : r->SetUInt64(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_BOOL: {
      if (!j.is_boolean()) fail(key, "expected true or false, got " + typeName(j));
      rep ? r->AddBool(&m, f, j.get<bool>()) : r->SetBool(&m, f, j.get<bool>());
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_STRING: {
      if (!j.is_string()) fail(key, "expected a string, got " + typeName(j));
      const auto v = j.get<std::string>();
      const auto choices = choicesOf(f);
      if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
        fail(key, "'" + v + "' is not one of " + f->options().GetExtension(schema::choices));
      }
      rep ? r->AddString(&m, f, v) : r->SetString(&m, f, v);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_ENUM: {
      if (!j.is_string()) fail(key, "expected a string, got " + typeName(j));
      const auto* value = f->enum_type()->FindValueByName(j.get<std::string>());
      if (value == nullptr) fail(key, "unknown value '" + j.get<std::string>() + "'");
      rep ? r->AddEnum(&m, f, value) : r->SetEnum(&m, f, value);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_MESSAGE: {
      if (!j.is_object()) fail(key, "expected an object, got " + typeName(j));
      pb::Message* sub = rep ? r->AddMessage(&m, f) : r->MutableMessage(&m, f);
      messageFromJson(j, *sub, key);
      break;
    }
  }
}

void applyDefault(pb::Message& m, const pb::FieldDescriptor* f) {
  const pb::Reflection* r = m.GetReflection();
  const auto& o = f->options();
  if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_STRING) {
    if (o.HasExtension(schema::default_string) && r->GetString(m, f).empty()) {
      r->SetString(&m, f, o.GetExtension(schema::default_string));
    }
    return;
  }
  if (!o.HasExtension(schema::default_value)) return;
  const double v = o.GetExtension(schema::default_value);
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: r->SetDouble(&m, f, v); break;
    case pb::FieldDescriptor::CPPTYPE_FLOAT: r->SetFloat(&m, f, static_cast<float>(v)); break;
    case pb::FieldDescriptor::CPPTYPE_INT32: r->SetInt32(&m, f, static_cast<std::int32_t>(v)); break;
    case pb::FieldDescriptor::CPPTYPE_INT64: r->SetInt64(&m, f, static_cast<std::int64_t>(v)); break;
    case pb::FieldDescriptor::CPPTYPE_UINT32: r->SetUInt32(&m, f, static_cast<std::uint32_t>(v)); break;
    case pb::FieldDescriptor::CPPTYPE_UINT64: r->SetUInt64(&m, f, static_cast<std::uint64_t>(v)); break;
    default: break;
  }
}

nlohmann::json scalarToJson(const pb::Message& m, const pb::FieldDescriptor* f, int index) {
  const pb::Reflection* r = m.GetReflection();
  const bool rep = f->is_repeated();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: return rep ? r->GetRepeatedDouble(m, f, index) : r->GetDouble(m, f);
    case pb::FieldDescriptor::CPPTYPE_FLOAT: return rep ? r->GetRepeatedFloat(m, f, index) : r->GetFloat(m, f);
    case pb::FieldDescriptor::CPPTYPE_INT32: return rep ? r->GetRepeatedInt32(m, f, index) : r->GetInt32(m, f);
    case pb::FieldDescriptor::CPPTYPE_INT64: return rep ? r->GetRepeatedInt64(m, f, index) : r->GetInt64(m, f);
    case pb::FieldDescriptor::CPPTYPE_UINT32: return rep ? r->GetRepeatedUInt32(m, f, index) : r->GetUInt32(m, f);
    case pb::FieldDescriptor::CPPTYPE_UINT64: return rep ? r->GetRepeatedUInt64(m, f, index) : r->GetUInt64(m, f);
    case pb::FieldDescriptor::CPPTYPE_BOOL: return rep ? r->GetRepeatedBool(m, f, index) : r->GetBool(m, f);
    case pb::FieldDescriptor::CPPTYPE_STRING: return rep ? r->GetRepeatedString(m, f, index) : r->GetString(m, f);
    case pb::FieldDescriptor::CPPTYPE_ENUM: return (rep ? r->GetRepeatedEnum(m, f, index) : r->GetEnum(m, f))->name();
    case pb::FieldDescriptor::CPPTYPE_MESSAGE:
      return messageToJson(rep ? r->GetRepeatedMessage(m, f, index) : r->GetMessage(m, f));
  }
  return nullptr;
}

}  // namespace

void messageFromJson(const nlohmann::json& json, pb::Message& message, const std::string& path) {
  if (!json.is_object()) fail(path, "expected an object, got " + typeName(json));
  const pb::Descriptor* d = message.GetDescriptor();
  const pb::Reflection* r = message.GetReflection();
  for (const auto& [name, value] : json.items()) {
    const std::string key = path + "." + name;
    const pb::FieldDescriptor* f = d->FindFieldByName(name);
    if (f == nullptr) {
      std::string allowed;
      for (int i = 0; i < d->field_count(); ++i) allowed += (i ? ", " : "") + d->field(i)->name();
      fail(key, "unknown key (allowed: " + allowed + ")");
    }
    if (f->is_repeated()) {
      if (!value.is_array()) fail(key, "expected an array, got " + typeName(value));
      for (std::size_t i = 0; i < value.size(); ++i) {
        setScalar(value[i], message, f, key + "[" + std::to_string(i) + "]");
      }
    } else {
      setScalar(value, message, f, key);
    }
  }
  for (int i = 0; i < d->field_count(); ++i) {
    const pb::FieldDescriptor* f = d->field(i);
    if (f->is_repeated() || json.contains(f->name())) continue;
    if (f->options().GetExtension(schema::required)) fail(path + "." + f->name(), "required key is missing");
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      if (!hasRequiredField(f->message_type())) {
        messageFromJson(nlohmann::json::object(), *r->MutableMessage(&message, f), path + "." + f->name());
      }
    } else {
      applyDefault(message, f);
    }
  }
}

void messageFromJsonText(const std::string& text, pb::Message& message, const std::string& path) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double range (e.g. 1e400).
    fail(path, std::string("malformed JSON: ") + e.what());
  }
  messageFromJson(json, message, path);
}

nlohmann::json messageToJson(const pb::Message& message) {
  nlohmann::json out = nlohmann::json::object();
  std::vector<const pb::FieldDescriptor*> fields;
  message.GetReflection()->ListFields(message, &fields);
  for (const auto* f : fields) {
    if (f->is_repeated()) {
      nlohmann::json arr = nlohmann::json::array();
      const int n = message.GetReflection()->FieldSize(message, f);
      for (int i = 0; i < n; ++i) arr.push_back(scalarToJson(message, f, i));
      out[f->name()] = arr;
    } else {
      out[f->name()] = scalarToJson(message, f, 0);
    }
  }
  return out;
}

}  // namespace rovercosim::runtime
