#pragma once
// Strict parsing of command-line and spec values: the whole text must be consumed,
// and errors name the flag or field (`what`).
#include <cstdint>
#include <string>
#include <vector>

namespace rdfl {

std::vector<std::string> Split(const std::string& text, char sep);
std::string Trim(const std::string& text);
double ParseDouble(const std::string& text, const std::string& what);  // finite only
long long ParseInt(const std::string& text, const std::string& what);
std::uint64_t ParseUint64(const std::string& text, const std::string& what);
std::vector<double> ParseDoubleList(const std::string& text, const std::string& what);
// The shortest of %.15g … %.17g that ParseDouble reads back as exactly v (0.1, not 0.1000…01).
std::string RoundTripText(double v);

}  // namespace rdfl
