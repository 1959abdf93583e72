#pragma once
// Absolute paths of the built binaries, plugins and this folder, for the tests that run
// them. Their values are in a source generated at configure time
// (build/test/generated/test_paths.cc), not in compile definitions or a generated header:
// they differ between two clones, so only that one object misses the compiler cache when
// a fresh clone in another folder is built (issue 28). The macros keep the names the
// tests use; each expands to a `const char*`.
namespace rdfl::test::paths {
extern const char* const kRdflBinary;
extern const char* const kTestSourceDir;
extern const char* const kMpiexec;  // defined only where CMake found MPI
extern const char* const kPluginFixtureBadVersion;
extern const char* const kPluginFixtureNoEntry;
extern const char* const kPluginFixtureDuplicate;
extern const char* const kPluginFixtureThrows;
extern const char* const kPluginFixtureBadModels;
extern const char* const kPluginFixtureThrowing;
extern const char* const kPluginLqrFixture;
extern const char* const kPluginLinearPoint;
extern const char* const kPluginWindyCorridor;
}  // namespace rdfl::test::paths

#define RDFL_BINARY ::rdfl::test::paths::kRdflBinary
#define RDFL_TEST_SOURCE_DIR ::rdfl::test::paths::kTestSourceDir
#define RDFL_MPIEXEC ::rdfl::test::paths::kMpiexec
#define RDFL_PLUGIN_FIXTURE_bad_version ::rdfl::test::paths::kPluginFixtureBadVersion
#define RDFL_PLUGIN_FIXTURE_no_entry ::rdfl::test::paths::kPluginFixtureNoEntry
#define RDFL_PLUGIN_FIXTURE_duplicate ::rdfl::test::paths::kPluginFixtureDuplicate
#define RDFL_PLUGIN_FIXTURE_throws ::rdfl::test::paths::kPluginFixtureThrows
#define RDFL_PLUGIN_FIXTURE_bad_models ::rdfl::test::paths::kPluginFixtureBadModels
#define RDFL_PLUGIN_FIXTURE_throwing ::rdfl::test::paths::kPluginFixtureThrowing
#define RDFL_PLUGIN_LQR_FIXTURE ::rdfl::test::paths::kPluginLqrFixture
#define RDFL_PLUGIN_LINEAR_POINT ::rdfl::test::paths::kPluginLinearPoint
#define RDFL_PLUGIN_WINDY_CORRIDOR ::rdfl::test::paths::kPluginWindyCorridor
