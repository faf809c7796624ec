#pragma once
/// @file
/// Strict JSON documents: the scene files of the sim module and the option
/// files of the modules and programs (docs/architecture.md, "Options").
///
///  - parse_json(): a syntax error is an IoError naming the line and column;
///  - JsonNode: a value with its key path ("objects[2].size",
///    "front_end.matcher.min_score"), so that every content error names the
///    key: an InvalidArgument whose message reads "<document>: key '<path>'
///    <what is wrong>" and whose value() is the path;
///  - options_to_json() / options_from_json(): an options struct written and
///    read through its visit_fields() (one list of the fields, next to the
///    struct; found by argument-dependent lookup). Every field is written, in
///    the order of visit_fields; a file may leave fields out (they keep their
///    values); a key that is not a field is an error naming it. Booleans,
///    integers, doubles (±infinity as "inf" / "-inf"), strings, enums with
///    enum_names(E) (their names as strings) and nested structs with their
///    own visit_fields are supported.
///
/// Internal (nlohmann-json): included by compiled sources and programs, not
/// by installed headers, and not installed.

#include "horopter/error.hpp"

#include <cmath>
#include <concepts>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace horopter::detail {

/// Documents are read as nlohmann::json (objects sorted by key, as the scene
/// reader has always iterated them); options are written as OrderedJson
/// (fields in the order of visit_fields).
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

/// "line L, column C" of a byte offset in text (1-based).
inline std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

/// Parses text; a syntax error throws IoError("<document>: malformed JSON at
/// line L, column C: ...", file, "line L, column C"), a number too large for
/// a double IoError("<document>: malformed JSON: ... number overflow ...", file).
inline Json parse_json(const std::string& text, const std::string& document, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte is the 1-based position just past the offending character.
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    throw IoError(document + ": malformed JSON at " + line_column(text, at) + ": " + e.what(), file,
                  line_column(text, at));
  } catch (const Json::exception& e) {
    // A number beyond double (1e400) is out_of_range.406, not a parse_error
    // (found by fuzzing: docs/fuzzing.md).
    throw IoError(document + ": malformed JSON: " + e.what(), file);
  }
}

/// The whole file as text (IoError "<document>: cannot open the file").
inline std::string read_text_file(const std::filesystem::path& path, const std::string& document) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(document + ": cannot open the file", path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A JSON value with its key path, for error messages that name the key.
class JsonNode {
 public:
  JsonNode(const Json& j, std::string path, const std::string& document, const std::string& file)
      : j_(j), path_(std::move(path)), document_(document), file_(file) {}

  [[noreturn]] void fail(const std::string& what, const std::string& key = {}) const {
    const std::string p = key.empty() ? path_ : sub(key);
    throw InvalidArgument(document_ + ": key '" + p + "' " + what, file_, p);
  }
  [[nodiscard]] std::string sub(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[nodiscard]] bool has(const std::string& key) const { return j_.is_object() && j_.contains(key); }
  [[nodiscard]] JsonNode at(const std::string& key) const {
    if (!has(key)) fail("is missing", key);
    return JsonNode(j_.at(key), sub(key), document_, file_);
  }
  [[nodiscard]] JsonNode item(std::size_t i) const {
    return JsonNode(j_.at(i), path_ + "[" + std::to_string(i) + "]", document_, file_);
  }
  [[nodiscard]] std::size_t size() const { return j_.size(); }
  [[nodiscard]] const Json& raw() const { return j_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  /// Must be an object whose keys are all in `allowed`.
  template <class Names>
  void object(const Names& allowed) const {
    if (!j_.is_object()) fail("must be an object");
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      bool ok = false;
      for (const auto& a : allowed) ok = ok || it.key() == a;
      if (!ok) fail("is not a known key here", it.key());
    }
  }
  void object(std::initializer_list<const char*> allowed) const { object<std::initializer_list<const char*>>(allowed); }
  void array() const {
    if (!j_.is_array()) fail("must be an array");
  }
  [[nodiscard]] double number() const {
    if (!j_.is_number()) fail("must be a number");
    const double v = j_.get<double>();
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
  [[nodiscard]] double number(const std::string& key, double def) const { return has(key) ? at(key).number() : def; }
  [[nodiscard]] double positive(const std::string& key, double def) const {
    const double v = number(key, def);
    if (!(v > 0)) at(key).fail("must be > 0");
    return v;
  }
  [[nodiscard]] long long integer(long long lo, long long hi) const {
    if (!j_.is_number_integer()) fail("must be an integer");
    const long long v = j_.get<long long>();
    if (v < lo || v > hi) fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }
  [[nodiscard]] int integer(const std::string& key, int def, int lo, int hi) const {
    return has(key) ? static_cast<int>(at(key).integer(lo, hi)) : def;
  }
  [[nodiscard]] bool boolean() const {
    if (!j_.is_boolean()) fail("must be true or false");
    return j_.get<bool>();
  }
  [[nodiscard]] std::string string() const {
    if (!j_.is_string()) fail("must be a string");
    return j_.get<std::string>();
  }
  [[nodiscard]] std::string string(const std::string& key, const std::string& def) const {
    return has(key) ? at(key).string() : def;
  }

 private:
  const Json& j_;
  std::string path_;
  const std::string& document_;
  const std::string& file_;
};

// ---- options structs through visit_fields ----

/// A visitor that accepts any field (to detect visit_fields).
struct AnyField {
  template <class F>
  void operator()(const char*, F&) const {}
};
template <class T>
concept HasFields = requires(T& t) { visit_fields(t, AnyField{}); };
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { enum_names(E{}); };

template <HasFields T>
OrderedJson options_to_json(const T& options);

/// One field as JSON.
template <class F>
OrderedJson field_to_json(const F& v, const std::string& path) {
  if constexpr (HasFields<F>) {
    return options_to_json(v);
  } else if constexpr (NamedEnum<F>) {
    for (const auto& [e, name] : enum_names(F{}))
      if (e == v) return OrderedJson(name);
    throw InvalidArgument("options_to_json: key '" + path + "' holds a value without a name", {}, path);
  } else if constexpr (std::is_same_v<F, bool> || std::is_same_v<F, std::string>) {
    return OrderedJson(v);
  } else if constexpr (std::is_integral_v<F>) {
    return OrderedJson(v);
  } else if constexpr (std::is_floating_point_v<F>) {
    if (std::isnan(v)) throw InvalidArgument("options_to_json: key '" + path + "' is NaN", {}, path);
    if (std::isinf(v)) return OrderedJson(v > 0 ? "inf" : "-inf");
    return OrderedJson(v);
  } else {
    static_assert(sizeof(F) == 0, "options_to_json: unsupported field type");
  }
}

/// Every field of `options`, in the order of its visit_fields.
template <HasFields T>
OrderedJson options_to_json(const T& options) {
  OrderedJson j = OrderedJson::object();
  visit_fields(options, [&](const char* name, const auto& v) { j[name] = field_to_json(v, name); });
  return j;
}

template <HasFields T>
void options_from_json(const JsonNode& n, T& options);

/// One field from JSON (n is its node).
template <class F>
void field_from_json(const JsonNode& n, F& v) {
  if constexpr (HasFields<F>) {
    options_from_json(n, v);
  } else if constexpr (NamedEnum<F>) {
    const std::string s = n.string();
    std::string names;
    for (const auto& [e, name] : enum_names(F{})) {
      if (s == name) {
        v = e;
        return;
      }
      names += (names.empty() ? "" : ", ") + std::string(name);
    }
    n.fail("must be one of " + names);
  } else if constexpr (std::is_same_v<F, bool>) {
    v = n.boolean();
  } else if constexpr (std::is_same_v<F, std::string>) {
    v = n.string();
  } else if constexpr (std::is_integral_v<F>) {
    constexpr auto kMax = std::numeric_limits<long long>::max();
    constexpr long long hi = static_cast<unsigned long long>(std::numeric_limits<F>::max()) > static_cast<unsigned long long>(kMax)
                                 ? kMax
                                 : static_cast<long long>(std::numeric_limits<F>::max());
    v = static_cast<F>(n.integer(static_cast<long long>(std::numeric_limits<F>::lowest()), hi));
  } else if constexpr (std::is_floating_point_v<F>) {
    if (n.raw().is_string()) {
      const std::string s = n.raw().template get<std::string>();
      if (s != "inf" && s != "-inf") n.fail("must be a number (or \"inf\", \"-inf\")");
      v = s == "inf" ? std::numeric_limits<F>::infinity() : -std::numeric_limits<F>::infinity();
    } else {
      v = static_cast<F>(n.number());
    }
  } else {
    static_assert(sizeof(F) == 0, "options_from_json: unsupported field type");
  }
}

/// Reads the fields present in n (an object whose keys must all be fields).
template <HasFields T>
void options_from_json(const JsonNode& n, T& options) {
  std::vector<std::string> names;
  visit_fields(options, [&](const char* name, const auto&) { names.emplace_back(name); });
  n.object(names);
  visit_fields(options, [&](const char* name, auto& v) {
    if (n.has(name)) field_from_json(n.at(name), v);
  });
}

/// The options as text (2-space indented JSON, one final newline).
template <HasFields T>
std::string options_to_text(const T& options) {
  return options_to_json(options).dump(2) + "\n";
}

/// Options from text: the fields present replace those of `defaults`.
template <HasFields T>
T options_from_text(const std::string& text, const std::string& document, const std::string& file, T defaults = {}) {
  const Json j = parse_json(text, document, file);
  options_from_json(JsonNode(j, "", document, file), defaults);
  return defaults;
}

/// The value of "--config FILE" or "--config=FILE" in a command line, or "".
/// Programs read the file before parsing their command line, so that the
/// command line's options override the file's.
inline std::string config_argument(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) return argv[i + 1];
    if (a.rfind("--config=", 0) == 0) return a.substr(9);
  }
  return {};
}

}  // namespace horopter::detail
