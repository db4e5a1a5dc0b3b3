// Atomic file replacement with POSIX calls (open/write/close) and
// std::filesystem::rename; every step's error is checked.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "satinflow/error.hpp"

namespace satinflow {

namespace {

// Distinguishes temporary files of concurrent writes within one process.
std::atomic<unsigned long> temp_counter{0};

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
    throw OutputError("cannot write " + path.string() + ": " + reason);
}

// Writes all of `data` to `fd`, retrying short writes and EINTR.
// Returns 0 on success, else the errno value.
int write_all(int fd, std::string_view data) {
    const char* p = data.data();
    size_t left = data.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (n == 0) return EIO;  // should not happen for regular files
        p += n;
        left -= size_t(n);
    }
    return 0;
}

}  // namespace

AtomicFile::AtomicFile(const std::filesystem::path& path) : path_(path) {
    const std::filesystem::path name = path.filename();
    if (name.empty() || name == "." || name == "..") fail(path, std::strerror(EISDIR));

    // The temporary name keeps at most 200 bytes of the target's name, so that
    // it stays within the usual 255-byte limit of a file name.
    const std::string stem = name.string().substr(0, 200);
    // O_EXCL never reuses an existing file; a stale one left by an earlier
    // process with the same pid is skipped by trying the next counter value.
    for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
        temp_ = path.parent_path() / ("." + stem + ".tmp-" + std::to_string(::getpid()) + "-" +
                                      std::to_string(temp_counter.fetch_add(1)));
        fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ < 0 && errno != EEXIST) break;
    }
    if (fd_ < 0) fail(path, std::strerror(errno));
}

// From the constructor on, the temporary file exists and must go on any
// failure.
void AtomicFile::discard(int err) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::unlink(temp_.c_str());
    temp_.clear();
    fail(path_, std::strerror(err));
}

AtomicFile::~AtomicFile() {
    if (temp_.empty()) return;
    if (fd_ >= 0) ::close(fd_);
    ::unlink(temp_.c_str());
}

void AtomicFile::write(std::string_view data) {
    if (temp_.empty()) fail(path_, "written after it was committed or failed");
    if (int err = write_all(fd_, data)) discard(err);
}

void AtomicFile::commit() {
    if (temp_.empty()) fail(path_, "committed after it was committed or failed");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) discard(errno);
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec) {
        ::unlink(temp_.c_str());
        temp_.clear();
        fail(path_, ec.message());
    }
    temp_.clear();
}

void write_file_atomic(const std::filesystem::path& path, std::string_view data) {
    AtomicFile f(path);
    f.write(data);
    f.commit();
}

namespace {

// The pid in a temporary file's name ".<name>.tmp-<pid>-<counter>", or -1.
long temp_file_pid(const std::string& file) {
    if (file.size() < 2 || file[0] != '.') return -1;
    const size_t tmp = file.rfind(".tmp-");
    if (tmp == std::string::npos || tmp == 0) return -1;
    const size_t dash = file.find('-', tmp + 5);
    if (dash == std::string::npos || dash == tmp + 5 || dash + 1 == file.size()) return -1;
    auto digits = [&](size_t from, size_t to) {
        for (size_t i = from; i < to; ++i)
            if (file[i] < '0' || file[i] > '9') return false;
        return to - from <= 9;
    };
    if (!digits(tmp + 5, dash) || !digits(dash + 1, file.size())) return -1;
    return std::stol(file.substr(tmp + 5, dash - tmp - 5));
}

}  // namespace

int remove_stale_temp_files(const std::filesystem::path& dir) {
    int removed = 0;
    std::error_code ec;
    std::filesystem::directory_iterator it(dir.empty() ? "." : dir, ec);
    for (; !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        const long pid = temp_file_pid(it->path().filename().string());
        if (pid <= 0) continue;
        std::error_code fe;
        if (!it->is_regular_file(fe)) continue;
        // Gone: no such process (a process of another user is still alive).
        if (pid != ::getpid() && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH &&
            std::filesystem::remove(it->path(), fe))
            ++removed;
    }
    return removed;
}

void ensure_directory(const std::filesystem::path& dir) {
    if (dir.empty()) return;
    auto fail_dir = [&](const std::string& reason) {
        throw OutputError("cannot create directory " + dir.string() + ": " + reason);
    };
    std::error_code ec;
    auto st = std::filesystem::status(dir, ec);
    if (std::filesystem::is_directory(st)) return;
    if (std::filesystem::exists(st)) fail_dir(std::strerror(ENOTDIR));
    std::filesystem::create_directories(dir, ec);
    if (ec) fail_dir(ec.message());
    // create_directories reports success for some odd inputs; make sure.
    if (!std::filesystem::is_directory(dir, ec)) fail_dir(ec ? ec.message() : std::strerror(ENOTDIR));
}

}  // namespace satinflow
