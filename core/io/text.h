#pragma once
// Small, locale-independent text helpers shared by the text readers.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace puttkin::io {

/// One line of a text file without its line terminator (LF, CRLF or CR).
struct TextLine {
  std::string_view text;
  std::size_t number = 0;  ///< 1-based line number in the file
};

/// Splits `content` into lines. A UTF-8 byte-order mark at the start is skipped; a final
/// line without terminator is kept; an empty file gives no lines. The views point into
/// `content`, which must outlive them.
std::vector<TextLine> splitLines(std::string_view content);

/// Splits one line at every `delimiter`; empty fields are kept ("a,,b" -> 3 fields).
std::vector<std::string_view> splitFields(std::string_view line, char delimiter);

/// Splits at runs of spaces and tabs; no empty fields (for plain numeric tables).
std::vector<std::string_view> splitWhitespace(std::string_view line);

/// Removes leading and trailing spaces, tabs and one pair of surrounding double quotes.
std::string_view trimCell(std::string_view cell);

/// The delimiter of a header row: tab, comma or semicolon if present (in that order of
/// preference by count), otherwise a single space. Returns '\0' for an empty line.
char detectDelimiter(std::string_view headerLine);

/// What a table cell holds once parsed.
enum class CellKind {
  Number,   ///< a finite number, in `value`
  Missing,  ///< empty, "NaN", "nan", "N/A": the value is absent (value = NaN)
  Invalid,  ///< not a number, or not finite (inf, 1e999): an error for the caller
};
struct Cell {
  CellKind kind = CellKind::Invalid;
  double value = 0.0;
};

/// Parses a decimal number with '.' as separator whatever the locale (std::from_chars).
/// Surrounding spaces and quotes are ignored; a leading '+' is accepted.
Cell parseCell(std::string_view cell);

/// Human-readable quote of a cell for error messages, shortened to at most 40 characters.
std::string quoteCell(std::string_view cell);

/// Whole file as bytes. Throws ReadError when it cannot be opened or read, or when it is
/// larger than `maxBytes` (a guard against reading a device or a multi-GB file by mistake).
std::string readFileBytes(const std::string& path, std::size_t maxBytes = std::size_t{2} << 30);

}  // namespace puttkin::io
