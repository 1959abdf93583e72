#pragma once
// Where rdfl's outputs go: folders created with their parents (`--out runs/toy` in a
// fresh clone), and the temporaries that atomic writes leave behind when a run is killed.
// Every writer creates its folders through CreateFolders / CreateParentFolders, and
// WriteFileAtomic (json_io.h) calls CreateParentFolders itself, so "create the parents,
// then write atomically" is one call everywhere.
#include <string>
#include <vector>

namespace rdfl {

// Creates `dir` and every missing parent (mkdir -p). Throws InputError naming `flag`
// when a component exists but is not a folder, or cannot be created.
void CreateFolders(const std::string& dir, const std::string& flag = "--out");
// Creates the folder `path` is in (nothing for a bare file name).
void CreateParentFolders(const std::string& path, const std::string& flag = "--out");

// True for the name of a temporary WriteFileAtomic makes for `base`: "BASE.tmp.PID.N".
bool IsTemporaryOf(const std::string& file_name, const std::string& base);
// The process id in a temporary's name (0 if the name is not a temporary).
long TemporaryOwner(const std::string& file_name);

// Removes the temporaries of `bases` (of any file when `bases` is empty) in `dir` (left by runs killed
// mid-write). With `only_dead_owners`, a temporary whose process is alive on this host is kept (for folders
// written without a lock). Returns how many were removed.
int RemoveStrayTemporaries(const std::string& dir, const std::vector<std::string>& bases,
                           bool only_dead_owners);

}  // namespace rdfl
