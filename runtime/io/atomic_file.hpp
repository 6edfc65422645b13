// Result files that are never half-written: each is written to "<name>.tmp" in the same
// directory, fsynced and renamed into place. While a temporary file exists, a signal handler
// (runtime/io/interrupts.hpp) removes it. Temporary result files left by a killed run (SIGKILL)
// are removed when the next run into the directory starts (prepare_output_dir). Two runs into
// one directory at the same time are not supported.
#pragma once
#include <filesystem>
#include <string_view>

#include "runtime/io/output_error.hpp"

namespace gt {

// Writes `content` to path.tmp (same directory), fsyncs and renames it to path.
// (Testing aid: $GT_TEST_WRITE_DELAY_MS pauses that long between writing and renaming.)
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Creates the output directory if needed and checks that a file can be created in it (throws
// OutputError naming the directory and the reason); removes stale *.csv.tmp, *.json.tmp,
// *.png.tmp, *.toml.tmp, *.vtu.tmp, *.pvtu.tmp files of a killed earlier run.
void prepare_output_dir(const std::filesystem::path& dir);

}  // namespace gt
