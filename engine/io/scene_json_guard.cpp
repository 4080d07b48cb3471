// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_json_guard.hpp"

#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

#include "posturelab/io/scene_json_error.hpp"
#include "posturelab/io/scene_json_pointer.hpp"

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// Why the guard stopped the parse; thrown from inside nlohmann's parser, caught at the entry.
struct GuardRefusal {
  std::string message;
};

/// Builds the document from nlohmann's SAX events (Json::sax_parse) and watches them on the way.
/// Every event costs O(1) (a key O(its length)), so the parse is linear in the file. Two
/// quadratic costs of nlohmann's own builders are avoided: the parser-callback builder rescans
/// the enclosing array at the end of every object in it, and both builders insert a member into
/// an ordered_json object by searching its keys (ordered_map is a vector); here a member is
/// appended, the duplicate check being this class's own hash set. No recursion.
class ParseGuard {
 public:
  explicit ParseGuard(Json& document) : document_(document) {}

  bool null() { return place(nullptr); }
  bool boolean(bool value) { return place(value); }
  bool number_integer(Json::number_integer_t value) { return place(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return place(value); }
  bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) { return place(value); }
  bool string(Json::string_t& value) { return place(std::move(value)); }
  bool binary(Json::binary_t& value) { return place(Json::binary(std::vector<std::uint8_t>(value.begin(), value.end()))); }
  bool start_object(std::size_t /*size*/) { return open(Json::object()); }
  bool start_array(std::size_t /*size*/) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(Json::string_t& key) {
    Frame& object = frames_.back();
    if (!object.keys.insert(key).second)
      throw GuardRefusal{childPointer(path(frames_.size() - 1), key) + ": duplicate key (given twice in one object)"};
    object.key = key;
    // Appended, not searched for: the key is new (checked above).
    auto& members = object.value->get_ref<Json::object_t&>();
    members.emplace_back(std::move(key), nullptr);
    member_ = &members.back().second;
    return true;
  }
  /// Throws `error` as its own type (nlohmann's parse_error, out_of_range …), as Json::parse does.
  template <class Exception>
  bool parse_error(std::size_t /*position*/, const std::string& /*token*/, const Exception& error) {
    throw error;
  }

 private:
  struct Frame {
    bool isObject = false;
    std::size_t entries = 0;  ///< array: entries opened so far (the current one is entries − 1)
    std::string key;          ///< object: the current member's key
    std::unordered_set<std::string> keys;
    Json* value = nullptr;    ///< the container being filled (its parent does not grow meanwhile)
  };

  /// A value starts: it is counted and stored where it belongs (the document, the end of the
  /// enclosing array, or the member the last key opened). Returns where it is.
  template <class Value>
  Json* store(Value&& value) {
    countValue();
    if (frames_.empty()) {
      document_ = Json(std::forward<Value>(value));
      return &document_;
    }
    Frame& parent = frames_.back();
    if (!parent.isObject) {
      auto& entries = parent.value->get_ref<Json::array_t&>();
      entries.emplace_back(std::forward<Value>(value));
      return &entries.back();
    }
    *member_ = Json(std::forward<Value>(value));
    return member_;
  }
  template <class Value>
  bool place(Value&& value) {
    store(std::forward<Value>(value));
    return true;
  }

  /// A container starts: one more value, one level deeper.
  bool open(Json container) {
    if (frames_.size() + 1 > static_cast<std::size_t>(kMaxJsonDepth)) {
      countValue();
      throw GuardRefusal{pointer(frames_.size()) + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels (a scene needs 4)"};
    }
    const bool isObject = container.is_object();
    Json* stored = store(std::move(container));
    frames_.push_back(Frame{isObject, 0, {}, {}, stored});
    return true;
  }
  bool close() {
    if (!frames_.empty()) frames_.pop_back();
    return true;
  }

  /// A value starts: the enclosing array has one more entry.
  void countValue() {
    if (++values_ > kMaxJsonValues)
      throw GuardRefusal{pointer(frames_.size()) + ": more than " + std::to_string(kMaxJsonValues) +
                         " JSON values, far more than any scene has"};
    if (!frames_.empty() && !frames_.back().isObject) ++frames_.back().entries;
  }

  /// JSON pointer of the value the first `levels` open containers lead to ("" for the document).
  std::string path(std::size_t levels) const {
    std::string result;
    for (std::size_t k = 0; k < levels && k < frames_.size(); ++k) {
      const Frame& frame = frames_[k];
      result = frame.isObject ? childPointer(result, frame.key)
                              : childPointer(result, frame.entries == 0 ? 0 : frame.entries - 1);
    }
    return result;
  }
  /// The same for messages: "(document)" for the document itself.
  std::string pointer(std::size_t levels) const {
    std::string result = path(levels);
    return result.empty() ? "(document)" : result;
  }

  Json& document_;
  Json* member_ = nullptr;  ///< object: the value of the member the last key opened
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

}  // namespace

Result<nlohmann::ordered_json> parseGuardedJson(std::string_view text) {
  Json document;
  try {
    ParseGuard guard(document);
    Json::sax_parse(text.begin(), text.end(), &guard);
  } catch (const GuardRefusal& refusal) {
    return fail(refusal.message);
  } catch (const nlohmann::json::parse_error& error) {
    return fail(malformedJsonMessage(error));
  } catch (const nlohmann::json::exception& error) {
    return fail(malformedJsonMessage(error, text));
  }
  return document;
}

Json parseKeptJson(const std::string& text) {
  auto value = parseGuardedJson(text);
  if (!value) return Json(Json::value_t::discarded);
  return std::move(value).value();
}

}  // namespace posturelab
