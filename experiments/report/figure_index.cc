#include "experiments/report/figure_index.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "experiments/io/json_io.h"

namespace rdfl {

namespace {

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

std::string Cell(std::string text) {  // a Markdown table cell: '|' and line breaks escaped
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

}  // namespace

void FigureIndex::Add(const std::string& stem, const std::string& what) {
  for (auto& e : entries_)
    if (e.first == stem) {
      e.second = what;
      return;
    }
  entries_.push_back({stem, what});
}

void FigureIndex::Write(const std::string& folder, const std::string& heading,
                        const std::string& command) const {
  const std::string path = folder + "/figures.md";
  std::map<std::string, std::string> rows;  // stem -> table row; sorted by file name
  std::ifstream old(path);
  for (std::string line; std::getline(old, line);) {
    if (line.rfind("| [", 0) != 0) continue;
    const auto close = line.find("](");
    if (close == std::string::npos) continue;
    std::string stem = line.substr(3, close - 3);
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".png") == 0) stem.resize(stem.size() - 4);
    if (Exists(folder + "/" + stem + ".png")) rows[stem] = line;
  }
  for (const auto& [stem, what] : entries_)
    rows[stem] = Cat("| [", stem, ".png](", stem, ".png) | ", Cell(what), " | `", command, "` |");
  std::ostringstream md;
  md << "# " << heading << "\n\nEach figure is a PNG, an SVG and the gnuplot script (`.gp`, data inline) "
     << "that draws both; one colour, dash and marker per method in every figure "
     << "(experiments/report/method_style.cc).\n\n| figure | what it shows | written by |\n|---|---|---|\n";
  for (const auto& [stem, row] : rows) md << row << "\n";
  WriteFileAtomic(path, md.str());
}

std::string FileTag(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '.' || c == '-' || c == '_')
      out += static_cast<char>(c);
    else if (out.empty() || out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

}  // namespace rdfl
