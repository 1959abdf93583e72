#pragma once
// figures.md: the index of a folder's figures — each file, what it shows, the command that
// wrote it — so that a reader of a sweep folder or of docs/figures need not guess what
// `javg_vs_lambda_...png` holds.
#include <string>
#include <vector>

namespace rdfl {

class FigureIndex {
 public:
  // `stem` is the figure's file name without extension (STEM.png, .svg and .gp exist).
  void Add(const std::string& stem, const std::string& what);
  // Writes FOLDER/figures.md. Entries of an earlier index of the same folder whose PNG
  // still exists and that this index does not rewrite are kept, so that writing some
  // figures (one `reproduce` target) does not drop the others from the index.
  void Write(const std::string& folder, const std::string& heading, const std::string& command) const;
  const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, std::string>> entries_;  // (stem, what)
};

// A file-name part from free text: letters, digits, '.', '-' and '_' kept, anything
// else one '-' ("uniform:0.5:1;exclude=train" -> "uniform-0.5-1-exclude-train").
std::string FileTag(const std::string& text);

}  // namespace rdfl
