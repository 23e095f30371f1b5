#include "harness/common/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <string>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace {

// Unique among writers into one shared folder: the host tells nodes apart, the pid processes on
// one node, the counter writes (and threads) in one process. Hosts can still repeat (containers
// with a copied hostname, names cut at 63 characters), so the caller also creates the file with
// O_EXCL and takes the next name when one exists: two writers never share a temporary file.
std::string TemporaryName(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    char host[64] = "host";
    gethostname(host, sizeof host - 1);
    return path.string() + ".tmp." + host + "." + std::to_string(getpid()) + "." +
           std::to_string(counter++);
}

// Creates a new temporary file beside `path` that no other writer has; returns its descriptor.
int CreateTemporaryFile(const std::filesystem::path& path, std::string* temporary) {
    constexpr int kAttempts = 100;
    for (int attempt = 0;; ++attempt) {
        *temporary = TemporaryName(path);
        const int fd = ::open(temporary->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd >= 0) return fd;
        if (errno != EEXIST || attempt + 1 == kAttempts)
            throw Error(*temporary + ": cannot create: " + ErrnoText(errno));
    }
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.parent_path().string() + ": cannot create folder: " + ec.message());
    std::string temporary;
    const int fd = CreateTemporaryFile(path, &temporary);
    size_t written = 0;
    while (written < content.size()) {
        const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string why = ErrnoText(errno);
            ::close(fd);
            ::unlink(temporary.c_str());
            throw Error(temporary + ": write failed: " + why);
        }
        written += static_cast<size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string why = ErrnoText(errno);
        ::unlink(temporary.c_str());
        throw Error(temporary + ": cannot flush: " + why);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string why = ErrnoText(errno);
        ::unlink(temporary.c_str());
        throw Error(path.string() + ": cannot rename the temporary file into place: " + why);
    }
}

}  // namespace rgbdbench::harness
