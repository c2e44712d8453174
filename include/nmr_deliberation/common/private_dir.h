// A private folder: made by mkdtemp under $TMPDIR (or /tmp), removed with
// everything in it when its owner goes. The planner client writes each
// problem into one; the live theory copies each rule folder into one.
#ifndef NMR_DELIBERATION_COMMON_PRIVATE_DIR_H_
#define NMR_DELIBERATION_COMMON_PRIVATE_DIR_H_

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation {

class PrivateDir {
 public:
  // A new folder named `prefix`.XXXXXX; kIo naming it when it cannot be
  // made.
  static Expected<PrivateDir> Create(std::string_view prefix) {
    std::error_code error;
    std::filesystem::path base = std::filesystem::temp_directory_path(error);
    if (error) base = "/tmp";
    const std::string pattern =
        (base / (std::string(prefix) + ".XXXXXX")).string();
    // mkdtemp fills in the copy, even when it fails: the error names the
    // pattern.
    std::string path = pattern;
    if (::mkdtemp(path.data()) == nullptr) {
      const int err = errno;
      return Unexpected(ErrorCode::kIo, "cannot create a private folder " +
                                            pattern + ": " +
                                            std::strerror(err));
    }
    return PrivateDir(path);
  }
  PrivateDir(PrivateDir&& other) noexcept
      : path_(std::exchange(other.path_, std::filesystem::path())) {}
  PrivateDir& operator=(PrivateDir&&) = delete;
  PrivateDir(const PrivateDir&) = delete;
  PrivateDir& operator=(const PrivateDir&) = delete;
  ~PrivateDir() {
    if (!path_.empty()) {
      std::error_code ignored;
      std::filesystem::remove_all(path_, ignored);
    }
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  explicit PrivateDir(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

}  // namespace nmr_deliberation

#endif  // NMR_DELIBERATION_COMMON_PRIVATE_DIR_H_
