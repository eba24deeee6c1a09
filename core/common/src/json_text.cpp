#include "exo/common/json_text.hpp"

#include <algorithm>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/parse_number.hpp"

namespace exo {

namespace {

struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

TextPosition positionOf(std::string_view text, std::size_t byte) {
  TextPosition p;
  const std::size_t end = std::min(byte, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

bool isBlank(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; });
}

// The number the parser could not hold: "number overflow parsing '1e400'" names it; the text
// is searched for it so the message can give the line and the key in front of it.
std::string overflowMessage(std::string_view text, const std::string& what) {
  const auto a = what.find('\''), b = what.rfind('\'');
  if (a == std::string::npos || b <= a) return "a number in it is too large";
  const std::string token = what.substr(a + 1, b - a - 1);
  const std::size_t at = text.find(token);
  std::string out = "the number " + quoteExcerpt(token) + " is too large (numbers must be finite)";
  if (at == std::string::npos) return out;
  // The key in front of the number, when it is a member of an object: "...": <spaces> token.
  std::size_t k = at;
  while (k > 0 &&
         (text[k - 1] == ' ' || text[k - 1] == '\t' || text[k - 1] == '\n' || text[k - 1] == '\r'))
    --k;
  if (k > 0 && text[k - 1] == ':') {
    std::size_t close = text.rfind('"', k - 1);
    std::size_t open = close == std::string_view::npos || close == 0 ? std::string_view::npos
                                                                     : text.rfind('"', close - 1);
    if (open != std::string_view::npos)
      out = "\"" + std::string(text.substr(open + 1, std::min<std::size_t>(close - open - 1, 40))) +
            "\" is " + quoteExcerpt(token) + ", too large (numbers must be finite)";
  }
  return out + " at line " + std::to_string(positionOf(text, at).line);
}

// The parser's text, which quotes the token it stopped at: at most 240 characters of it.
std::string details(const char* what) {
  constexpr std::size_t kMax = 240;
  const std::string_view text(what);
  return "\nDetails: " + std::string(text.substr(0, kMax)) + (text.size() > kMax ? "..." : "");
}

}  // namespace

std::size_t findJsonNestingExcess(std::string_view text, int limit) {
  int depth = 0;
  std::size_t line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character, whatever it is, cannot end the string
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return line;
    } else if (c == ']' || c == '}') {
      --depth;  // unbalanced text is the parser's to report
    }
  }
  return 0;
}

nlohmann::json parseJsonText(std::string_view text, const std::string& source,
                             const std::string& field, const std::string& kind) {
  const std::string in = source + ": ";
  if (isBlank(text))
    throw InputError(field, in + "the file is empty (a " + kind + " is a JSON object)");
  if (const std::size_t line = findJsonNestingExcess(text))
    throw InputError(field, in + "arrays or objects are nested deeper than " +
                                std::to_string(kMaxJsonDepth) + " levels at line " +
                                std::to_string(line) + "; this is not a " + kind);
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based; past the end means the text stopped before the value was complete.
    const TextPosition at = positionOf(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string summary;
    if (e.byte >= text.size())
      summary = "the file is cut off at line " + std::to_string(at.line) +
                " (it ends before the JSON text is complete)";
    else
      summary = "the file is not valid JSON at line " + std::to_string(at.line) + ", column " +
                std::to_string(at.column) + "; this is not a " + kind + " file";
    throw InputError(field, in + summary + details(e.what()));
  } catch (const nlohmann::json::exception& e) {  // out_of_range 406: a number overflows
    throw InputError(field, in + overflowMessage(text, e.what()) + details(e.what()));
  }
}

std::string describeJsonValue(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::string:
      return "the text " + quoteExcerpt(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array:
      return value.empty() ? "an empty array" : "an array";
    case nlohmann::json::value_t::object:
      return value.empty() ? "an empty object" : "an object";
    case nlohmann::json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::number_integer:
      return "the number " + std::to_string(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return "the number " + std::to_string(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return "the number " + formatNumber(value.get<double>());
    default:
      return "a value of another kind";
  }
}

}  // namespace exo
