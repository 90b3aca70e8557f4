#pragma once
// Private to io/: strict JSON parsing and typed, path-aware field access shared by the
// scenario and plan readers. Every failure becomes an io::InputError naming file and JSON path.

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "htamp/io/error.hpp"

#include "htamp/io/detail/limits.hpp"

namespace htamp::io::detail {

using Json = nlohmann::json;


/// A short description of a value for error messages ("a string", "the number 3").
inline std::string describe(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      std::string s = j.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      return "the string " + Json(s).dump(-1, ' ', true, Json::error_handler_t::replace);
    }
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "the number " + j.dump();
    case Json::value_t::array: return "an array of " + std::to_string(j.size());
    case Json::value_t::object: return "an object";
    default: return "a value of another kind";
  }
}

/// "line L, column C" of a byte offset (1-based, as editors count).
inline std::string line_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// Parses JSON text strictly: syntax errors with line and column, numbers out of double range,
/// duplicate keys (nlohmann would silently keep the last) and absurd nesting are all errors.
inline Json parse_strict(std::string_view text, const std::string& file) {
  struct Frame {
    bool is_array = false;
    std::size_t index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto path_of = [&stack]() {
    std::string p;
    for (const Frame& f : stack) {
      if (f.is_array) {
        p += '[';  // appended piecewise: GCC 12 warns (falsely) on "[" + std::string at -O2
        p += std::to_string(f.index);
        p += ']';
      } else if (!f.key.empty() || !f.keys.empty()) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  };
  auto child_done = [&stack]() {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  };
  // A frame's own path must not include its current key, so trim it while building.
  auto container_path = [&]() {
    if (stack.empty()) return std::string();
    Frame top = std::move(stack.back());
    stack.pop_back();
    std::string p = path_of();
    stack.push_back(std::move(top));
    return p;
  };

  Json::parser_callback_t cb = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (stack.size() >= max_depth)
          throw InputError(file, path_of(), "nested more than " + std::to_string(max_depth) +
                                                " levels deep");
        stack.push_back(Frame{event == Json::parse_event_t::array_start, 0, {}, {}});
        break;
      case Json::parse_event_t::key: {
        Frame& f = stack.back();
        std::string k = parsed.get<std::string>();
        if (!f.keys.insert(k).second) {
          std::string p = container_path();
          throw InputError(file, (p.empty() ? "" : p + ".") + k,
                           "duplicate key \"" + k + "\" (each key may appear once)");
        }
        f.key = std::move(k);
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        child_done();
        break;
      case Json::parse_event_t::value: child_done(); break;
    }
    return true;
  };

  try {
    return Json::parse(text.begin(), text.end(), cb, /*allow_exceptions=*/true,
                       /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    // nlohmann's message already says what it read; keep only the part after the position.
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(file, line_column(text, byte), "not valid JSON: " + reason);
  } catch (const Json::out_of_range& e) {
    // A number too large for a double (1e400): find it for the position.
    std::string what = e.what();
    std::string token;
    const auto q = what.find('\'');
    if (q != std::string::npos) token = what.substr(q + 1, what.rfind('\'') - q - 1);
    const std::size_t at = token.empty() ? std::string_view::npos : text.find(token);
    throw InputError(file, at == std::string_view::npos ? path_of() : line_column(text, at),
                     "number " + token + " is out of range (expected a finite number)");
  } catch (const Json::exception& e) {
    throw InputError(file, path_of(), std::string("not valid JSON: ") + e.what());
  }
}

/// Typed access to a parsed document. Every accessor takes the JSON path of the value so that
/// failures name it; `warnings` collects unknown keys.
class Reader {
 public:
  Reader(std::string file, std::vector<std::string>* warnings)
      : file_(std::move(file)), warnings_(warnings) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& path, const std::string& detail) const {
    throw InputError(file_, path, detail);
  }

  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
  static std::string at(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  const Json& object(const Json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object, got " + describe(j));
    return j;
  }

  /// The value of a required key of an object.
  const Json& require(const Json& obj, const std::string& path, const char* key) const {
    object(obj, path);
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), std::string("missing required key \"") + key + "\"");
    return *it;
  }
  /// The value of an optional key, or nullptr.
  const Json* optional(const Json& obj, const std::string& path, const char* key) const {
    object(obj, path);
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  /// Warns once per key of `obj` that is not in `known`: ignored, never misread.
  void check_keys(const Json& obj, const std::string& path,
                  std::initializer_list<std::string_view> known) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (std::string_view k : known) ok = ok || it.key() == k;
      if (!ok && warnings_)
        warnings_->push_back(file_ + ": " + join(path, it.key()) + ": unknown key ignored");
    }
  }

  const Json& array(const Json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "expected an array, got " + describe(j));
    return j;
  }

  double number(const Json& j, const std::string& path, double limit = max_magnitude) const {
    if (!j.is_number()) fail(path, "expected a number, got " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v) || std::abs(v) > limit)
      fail(path, "expected a finite number of magnitude at most " + Json(limit).dump() + ", got " +
                     describe(j));
    return v;
  }
  double positive(const Json& j, const std::string& path) const {
    const double v = number(j, path);
    if (!(v > 0)) fail(path, "expected a positive length, got " + describe(j));
    return v;
  }
  double angle(const Json& j, const std::string& path) const { return number(j, path, max_angle); }

  std::uint64_t count(const Json& j, const std::string& path) const {
    if (j.is_number_unsigned()) return j.get<std::uint64_t>();
    if (j.is_number_integer() && j.get<std::int64_t>() >= 0)
      return static_cast<std::uint64_t>(j.get<std::int64_t>());
    fail(path, "expected a non-negative integer, got " + describe(j));
  }

  bool boolean(const Json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + describe(j));
    return j.get<bool>();
  }

  std::string string(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + describe(j));
    return j.get<std::string>();
  }
  /// A name: non-empty, at most 128 bytes, no control characters (names end up in SVG and logs).
  std::string name(const Json& j, const std::string& path) const {
    std::string s = string(j, path);
    if (s.empty()) fail(path, "expected a non-empty name");
    if (s.size() > 128) fail(path, "expected a name of at most 128 characters");
    for (unsigned char c : s)
      if (c < 0x20 || c == 0x7f) fail(path, "expected a name without control characters");
    return s;
  }
  /// One of a fixed set of strings; returns its index.
  std::size_t choice(const Json& j, const std::string& path,
                     std::initializer_list<std::string_view> options) const {
    std::string expected;
    std::size_t i = 0;
    const bool is_string = j.is_string();
    const std::string s = is_string ? j.get<std::string>() : std::string();
    for (std::string_view o : options) {
      if (is_string && s == o) return i;
      expected += (i ? " or \"" : "\"") + std::string(o) + "\"";
      ++i;
    }
    fail(path, "expected " + expected + ", got " + describe(j));
  }

  /// An array of exactly N numbers, each checked by `check` (number, positive or angle).
  template <std::size_t N, class Check>
  std::array<double, N> numbers(const Json& j, const std::string& path, Check check) const {
    if (!j.is_array() || j.size() != N)
      fail(path, "expected an array of " + std::to_string(N) + " numbers, got " + describe(j));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = check(j[i], at(path, i));
    return out;
  }
  template <std::size_t N>
  std::array<double, N> numbers(const Json& j, const std::string& path) const {
    return numbers<N>(j, path, [this](const Json& v, const std::string& p) { return number(v, p); });
  }

 private:
  std::string file_;
  std::vector<std::string>* warnings_;
};

}  // namespace htamp::io::detail
