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

// The same for a file written in parts: the temporary file is made by the
// constructor, filled by write() and renamed over the target by commit().
// Destroyed without a commit (an exception on the way), it removes its
// temporary file and leaves the target as it was. Every failure throws
// OutputError as above, and the temporary file is then gone.
class AtomicFile {
public:
    explicit AtomicFile(const std::filesystem::path& path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(std::string_view data);
    void commit();

private:
    [[noreturn]] void discard(int err);

    std::filesystem::path path_, temp_;
    int fd_ = -1;
};

// Removes the temporary files of write_file_atomic left in `dir` by
// processes that no longer run (killed between writing and renaming);
// those of running processes stay. Returns how many were removed; a folder
// that cannot be read removes nothing.
int remove_stale_temp_files(const std::filesystem::path& dir);

// Creates `dir` and any missing parents. Throws OutputError when it exists as
// something other than a directory or cannot be created. An empty path means
// the current directory and does nothing.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace satinflow
