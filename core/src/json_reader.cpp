// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/core/json_reader.hpp"

#include <cmath>
#include <fmt/format.h>
#include <set>
#include <vector>

#include "mrs/core/error.hpp"

namespace mrs {
namespace {

std::string kind_of(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return "an integer";
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string line_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return fmt::format("line {}, column {}", line, column);
}

// Cuts what a message quotes from the input, so that a 10^6-digit number cannot echo itself into the message.
std::string shortened(std::string text) {
  constexpr std::size_t kLongest = 160;
  if (text.size() > kLongest) text = text.substr(0, kLongest) + "...";
  return text;
}

// A first, DOM-free pass over the text that tracks the JSON path, so that a duplicate key is reported at its path
// (the last one would silently win otherwise). It is a SAX handler rather than a parser callback: nlohmann's callback
// parser rescans the enclosing array at every object end, which made a 10^6-element array take minutes.
// Syntax errors stop this pass quietly; the DOM pass that follows reports them with their position.
class DuplicateKeyCheck : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit DuplicateKeyCheck(const std::string& source) : source_(&source) {}

  bool null() override { return value(); }
  bool boolean(bool /*unused*/) override { return value(); }
  bool number_integer(number_integer_t /*unused*/) override { return value(); }
  bool number_unsigned(number_unsigned_t /*unused*/) override { return value(); }
  bool number_float(number_float_t /*unused*/, const string_t& /*unused*/) override { return value(); }
  bool string(string_t& /*unused*/) override { return value(); }
  bool binary(binary_t& /*unused*/) override { return value(); }
  bool start_object(std::size_t /*unused*/) override { return open(true); }
  bool start_array(std::size_t /*unused*/) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& name) override {
    Frame& frame = frames_.back();
    frame.key = name;
    if (!frame.keys.insert(name).second) {
      throw InputError(*source_, path(), "duplicate key \"" + shortened(name) + "\" (each key once per object)");
    }
    return true;
  }
  bool parse_error(std::size_t /*unused*/, const std::string& /*unused*/,
                   const nlohmann::detail::exception& /*unused*/) override {
    return false;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    std::size_t next_index;  // arrays: the index of the next element
  };
  bool value() {
    enter_element();
    return true;
  }
  bool open(bool object) {
    enter_element();
    frames_.push_back({object, {}, {}, 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  // A value starts inside an array: count it, so that paths name the element.
  void enter_element() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().next_index;
  }
  [[nodiscard]] std::string path() const {
    std::string out;
    for (const Frame& f : frames_) {
      if (f.object) {
        out += (out.empty() ? "" : ".") + shortened(f.key);
      } else {
        out += "[" + std::to_string(f.next_index == 0 ? 0 : f.next_index - 1) + "]";
      }
    }
    return out;
  }
  const std::string* source_;
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& source) {
  // A UTF-8 byte order mark is accepted, as in the CSV reader.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  // One mark at most: nlohmann's parser would skip a second one silently.
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    throw InputError(source, "line 1, column 1", "expected at most one byte order mark, found a second one");
  try {
    DuplicateKeyCheck check(source);
    nlohmann::json::sax_parse(text.begin(), text.end(), &check);
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's byte is 1-based and points just past the offending character.
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    throw InputError(source, line_column(text, byte), "malformed JSON: " + shortened(detail));
  } catch (const nlohmann::json::exception& e) {
    // Raised while parsing for values JSON allows but a double cannot hold (e.g. 1e400): nlohmann names the number
    // but not where it is, so the first place that number stands in the text is given.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    std::string detail = bracket == std::string::npos ? what : what.substr(bracket + 2);
    std::string position;
    if (const auto open = detail.find('\''); open != std::string::npos) {
      const auto close = detail.find('\'', open + 1);
      const std::string number =
          detail.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1);
      if (const auto at = text.find(number); !number.empty() && at != std::string_view::npos)
        position = line_column(text, at);
      detail = detail.substr(0, open) + "'" + shortened(number) + "'";
    }
    throw InputError(source, position, "unreadable JSON: " + detail + " (a number beyond the range of a double)");
  }
}

JsonCursor::JsonCursor(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

void JsonCursor::fail(const std::string& message) const {
  throw InputError(source_, path_.empty() ? std::string("(top level)") : path_, message);
}

void JsonCursor::expect_object(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail("expected an object, found " + kind_of(*value_));
  for (const auto& [key, member] : value_->items()) {
    bool known = false;
    for (std::string_view name : allowed) known = known || name == key;
    if (!known) {
      std::string list;
      for (std::string_view name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
      JsonCursor(member, source_, path_.empty() ? key : path_ + "." + key)
          .fail("unknown key \"" + key + "\" (expected one of: " + list + ")");
    }
  }
}

std::size_t JsonCursor::expect_array(std::optional<std::size_t> size) const {
  if (!value_->is_array()) fail("expected an array, found " + kind_of(*value_));
  if (size && value_->size() != *size)
    fail(fmt::format("expected an array of {} elements, found {}", *size, value_->size()));
  return value_->size();
}

bool JsonCursor::has(std::string_view key) const { return value_->is_object() && value_->contains(key); }

JsonCursor JsonCursor::at(std::string_view key) const {
  auto found = find(key);
  if (!found) fail("missing required key \"" + std::string(key) + "\"");
  return *found;
}

std::optional<JsonCursor> JsonCursor::find(std::string_view key) const {
  if (!value_->is_object()) fail("expected an object, found " + kind_of(*value_));
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonCursor(*it, source_, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

JsonCursor JsonCursor::at(std::size_t index) const {
  expect_array();
  if (index >= value_->size()) fail(fmt::format("expected at least {} elements", index + 1));
  return JsonCursor((*value_)[index], source_, fmt::format("{}[{}]", path_, index));
}

std::string JsonCursor::as_string() const {
  if (!value_->is_string()) fail("expected a string, found " + kind_of(*value_));
  return value_->get<std::string>();
}

bool JsonCursor::as_bool() const {
  if (!value_->is_boolean()) fail("expected true or false, found " + kind_of(*value_));
  return value_->get<bool>();
}

double JsonCursor::as_number() const {
  if (!value_->is_number()) fail("expected a number, found " + kind_of(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

std::int64_t JsonCursor::as_integer(std::int64_t lo, std::int64_t hi) const {
  std::int64_t v = 0;
  if (value_->is_number_unsigned()) {
    const auto u = value_->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) fail(fmt::format("expected an integer from {} to {}", lo, hi));
    v = static_cast<std::int64_t>(u);
  } else if (value_->is_number_integer()) {
    v = value_->get<std::int64_t>();
  } else if (value_->is_number_float()) {
    const double d = value_->get<double>();
    if (!std::isfinite(d) || std::floor(d) != d || d < static_cast<double>(lo) || d > static_cast<double>(hi))
      fail(fmt::format("expected an integer from {} to {}, found {}", lo, hi, d));
    v = static_cast<std::int64_t>(d);
  } else {
    fail("expected an integer, found " + kind_of(*value_));
  }
  if (v < lo || v > hi) fail(fmt::format("expected an integer from {} to {}, found {}", lo, hi, v));
  return v;
}

}  // namespace mrs
