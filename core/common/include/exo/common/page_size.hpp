#pragma once
// The paper sizes a printed page of the studio comes on (the marker sheet, the fitting report):
// their names and their exact sizes, portrait, in metres. The sheet's layout (core) and the
// page writer (widgets) read the size from here, so a page is laid out for the paper it is
// written on.

#include <string>
#include <string_view>

namespace exo {

enum class PageSize { A4, Letter };

struct PageDimensions {
  double width_m = 0.0;   ///< portrait width (m)
  double height_m = 0.0;  ///< portrait height (m)
};

/// A4 210 x 297 mm (ISO 216), Letter 8.5 x 11 in = 215.9 x 279.4 mm.
PageDimensions pageDimensions(PageSize size);

/// "A4" or "Letter" (as printed on a page and in messages).
std::string toLabel(PageSize size);

/// "a4" or "letter" (as typed on the command line and written to JSON).
std::string toString(PageSize size);

/// The size for "a4" or "letter" (any case). InputError (field "page") naming the value and
/// the accepted ones otherwise.
PageSize parsePageSize(std::string_view text);

}  // namespace exo
