// Writing output files so that readers never see a half-written file: the
// data goes to a temporary file in the target's folder, which is then renamed
// over the target. Failures are reported as OutputError.
#pragma once

#include <filesystem>
#include <string_view>

namespace satinflow {

// Writes `data` to `path`, replacing any existing file atomically (rename in
// the same folder). The temporary file is named .<name>.tmp-<pid>-<counter>.
// On failure the temporary file is removed, an existing target is left as it
// was, and OutputError("cannot write <path>: <reason>") is thrown.
// A symbolic link at `path` is replaced by a regular file, not followed, and
// the new file gets the default permissions (0666 minus the umask).
void write_file_atomic(const std::filesystem::path& path, std::string_view data);

// Creates `dir` and any missing parents. Throws OutputError when it exists as
// something other than a directory or cannot be created. An empty path means
// the current directory and does nothing.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace satinflow
