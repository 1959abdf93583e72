#pragma once
// A sweep cell's key: 16 hex digits of the 64-bit FNV-1a hash of its resolved settings as
// JSON text (EnumerateCells, and DefinitionCells, which rebuilds the keys from a manifest).
#include <string>

namespace rdfl {

std::string HashKey(const std::string& text);

}  // namespace rdfl
