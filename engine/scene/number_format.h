#pragma once
// Numbers as scene files write them: the shortest text that reads back to the same double, and
// strict parsing of a whole string as a number (used by --set).
#include <optional>
#include <string>
#include <string_view>

namespace chipdem {

// Shortest representation that round-trips ("7", "0.05", "1e-05", "-0.0"); always valid TOML
// (a float or an integer literal that a double key accepts). NaN and infinities become
// "nan", "inf", "-inf" (TOML spellings; the schema rejects them on load).
std::string formatShortest(double value);

// The whole of `text` (surrounding blanks allowed) as a number, or nothing. Accepts a leading
// '+', decimal and exponent forms, "nan", "inf".
std::optional<double> parseWholeDouble(std::string_view text);
std::optional<long long> parseWholeInteger(std::string_view text);

// `text` without leading and trailing blanks.
std::string_view trimBlanks(std::string_view text);

}  // namespace chipdem
