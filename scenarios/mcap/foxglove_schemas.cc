// The JSON schemas of dsloc's MCAP channels.
// Source: Foxglove schemas (docs.foxglove.dev/docs/visualization/message-schemas); JSON Schema.
#include "scenarios/mcap/foxglove_schemas.h"

#include <stdexcept>
#include <utility>

#include "sim/trace_format.h"

namespace dsloc::foxglove {
namespace {

Json Type(const char* t) { return Json{{"type", t}}; }
Json Num() { return Type("number"); }
Json Int() { return Type("integer"); }
Json Str() { return Type("string"); }
Json Array(Json items) { return Json{{"type", "array"}, {"items", std::move(items)}}; }

// An object schema; every listed property is required.
Json Object(std::initializer_list<std::pair<const char*, Json>> props) {
  Json properties = Json::object();
  Json required = Json::array();
  for (const auto& [k, v] : props) {
    properties[k] = v;
    required.push_back(k);
  }
  return Json{{"type", "object"}, {"properties", properties}, {"required", required}};
}

Json Titled(const char* title, Json schema) {
  Json out{{"title", title}};
  out.update(schema);
  return out;
}

Json Time() { return Object({{"sec", Int()}, {"nsec", Int()}}); }
Json Vec3() { return Object({{"x", Num()}, {"y", Num()}, {"z", Num()}}); }
Json Quat() { return Object({{"x", Num()}, {"y", Num()}, {"z", Num()}, {"w", Num()}}); }
Json PoseS() { return Object({{"position", Vec3()}, {"orientation", Quat()}}); }
Json Color() { return Object({{"r", Num()}, {"g", Num()}, {"b", Num()}, {"a", Num()}}); }
Json Nullable(const char* t) { return Json{{"type", Json::array({t, "null"})}}; }

Json Schema(std::string_view name) {
  if (name == "foxglove.PoseInFrame") {
    return Object({{"timestamp", Time()}, {"frame_id", Str()}, {"pose", PoseS()}});
  }
  if (name == "foxglove.PosesInFrame") {
    return Object({{"timestamp", Time()}, {"frame_id", Str()}, {"poses", Array(PoseS())}});
  }
  if (name == "foxglove.LaserScan") {
    return Object({{"timestamp", Time()},
                   {"frame_id", Str()},
                   {"pose", PoseS()},
                   {"start_angle", Num()},
                   {"end_angle", Num()},
                   {"ranges", Array(Num())},
                   {"intensities", Array(Num())}});
  }
  if (name == "foxglove.Grid") {
    const Json field = Object({{"name", Str()}, {"offset", Int()}, {"type", Int()}});
    Json data = Str();
    data["contentEncoding"] = "base64";
    return Object({{"timestamp", Time()},
                   {"frame_id", Str()},
                   {"pose", PoseS()},
                   {"column_count", Int()},
                   {"cell_size", Object({{"x", Num()}, {"y", Num()}})},
                   {"row_stride", Int()},
                   {"cell_stride", Int()},
                   {"fields", Array(field)},
                   {"data", data}});
  }
  if (name == "foxglove.FrameTransform") {
    return Object({{"timestamp", Time()},
                   {"parent_frame_id", Str()},
                   {"child_frame_id", Str()},
                   {"translation", Vec3()},
                   {"rotation", Quat()}});
  }
  if (name == "foxglove.SceneUpdate") {
    const Json cylinder = Object({{"pose", PoseS()},
                                  {"size", Vec3()},
                                  {"bottom_scale", Num()},
                                  {"top_scale", Num()},
                                  {"color", Color()}});
    const Json sphere = Object({{"pose", PoseS()}, {"size", Vec3()}, {"color", Color()}});
    const Json any = Type("object");
    const Json entity = Object({{"timestamp", Time()},
                                {"frame_id", Str()},
                                {"id", Str()},
                                {"lifetime", Time()},
                                {"frame_locked", Type("boolean")},
                                {"metadata", Array(any)},
                                {"arrows", Array(any)},
                                {"cubes", Array(any)},
                                {"spheres", Array(sphere)},
                                {"cylinders", Array(cylinder)},
                                {"lines", Array(any)},
                                {"triangles", Array(any)},
                                {"texts", Array(any)},
                                {"models", Array(any)}});
    const Json deletion = Object({{"timestamp", Time()}, {"type", Int()}, {"id", Str()}});
    return Object({{"deletions", Array(deletion)}, {"entities", Array(entity)}});
  }
  if (name == "foxglove.Log") {
    return Object({{"timestamp", Time()},
                   {"level", Int()},
                   {"message", Str()},
                   {"name", Str()},
                   {"file", Str()},
                   {"line", Int()}});
  }
  if (name == "dsloc.LocalizerStatus") {
    return Object({{"timestamp", Time()},
                   {"marking", Array(Str())},
                   {"variance_m2", Nullable("number")},
                   {"reliability_percent", Nullable("number")},
                   {"corruption_percent", Nullable("number")},
                   {"polygonal", Type("boolean")},
                   {"update", Str()},
                   {"behaviour", Str()},
                   {"source", Str()},
                   {"samples", Int()},
                   {"respread", Type("boolean")}});
  }
  throw std::invalid_argument("no JSON schema for '" + std::string(name) + "'");
}

}  // namespace

std::string JsonSchema(std::string_view name) {
  Json s = Titled(std::string(name).c_str(), Schema(name));
  return JsonText(s);
}

}  // namespace dsloc::foxglove
