#pragma once
// Writing result tables as CSV: '.' as decimal separator whatever the locale, units in the
// column names (e.g. "time_s,qw,qx,qy,qz,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s"), a missing
// value (NaN) as an empty field, LF line endings, RFC 4180 quoting where a cell needs it.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace puttkin::io {

/// A table of text cells, numbers already formatted (see formatNumber).
struct CsvTable {
  std::vector<std::string> header;             ///< column names, units in the name
  std::vector<std::vector<std::string>> rows;  ///< each exactly header.size() cells
};

/// `value` with `significantDigits` significant digits (clamped to 1..17), shortest form:
/// no trailing zeros, exponent only for very large or small magnitudes ("1.5e-07"), '.'
/// as decimal separator whatever the global or C locale (std::to_chars). NaN gives the empty
/// string (a missing value); infinities give "inf" and "-inf"; -0 gives "0".
std::string formatNumber(double value, int significantDigits);

/// One cell as RFC 4180 wants it: unchanged, or in double quotes with inner quotes
/// doubled when it holds a comma, a double quote, a CR or an LF.
std::string quoteCsvCell(const std::string& cell);

/// The table as CSV text: the header line, then one line per row, each ended by "\n".
/// Throws WriteError (no path) when a row has not header.size() cells.
std::string formatCsv(const CsvTable& table);

/// A numeric table as CSV text, numbers through formatNumber(value, significantDigits).
/// Throws WriteError (no path) when `rows` has not header.size() columns.
std::string formatCsvTable(const std::vector<std::string>& header, const Eigen::MatrixXd& rows,
                           int significantDigits = 10);

}  // namespace puttkin::io
