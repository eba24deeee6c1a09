#include "exo/common/page_size.hpp"

#include <algorithm>
#include <cctype>

#include "exo/common/check.hpp"

namespace exo {

PageDimensions pageDimensions(PageSize size) {
  if (size == PageSize::Letter) return {8.5 * 0.0254, 11.0 * 0.0254};
  return {0.210, 0.297};
}

std::string toLabel(PageSize size) {
  return size == PageSize::Letter ? "Letter" : "A4";
}

std::string toString(PageSize size) {
  return size == PageSize::Letter ? "letter" : "a4";
}

PageSize parsePageSize(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "a4") return PageSize::A4;
  if (lower == "letter") return PageSize::Letter;
  throw InputError("page", "Page size (page) = \"" + std::string(text) +
                               "\" is not accepted: expected \"a4\" or \"letter\"");
}

}  // namespace exo
