// ffplan_serve: ffplan kept running, one problem per request, so that a
// caller planning often pays the program's start-up once. Its operator new
// and delete are ffplan's (ffplan_allocator.cpp).
//
// Protocol (stdin/stdout, byte streams):
//   request   one line: ffplan's arguments separated by tabs, e.g.
//               -o<TAB>/abs/domain.pddl<TAB>-f<TAB>/abs/problem.pddl<LF>
//             (an argument cannot hold a tab or a line feed; a '\r' before
//             the line feed is dropped).
//   response  what `ffplan ARGS` prints on stdout (a line feed added if it
//             does not end with one), then the line
//               ffplan-serve: end <exit-code> <stderr-byte-count><LF>
//             then exactly <stderr-byte-count> bytes: what ffplan printed on
//             stderr. The response is flushed at once.
// Each request runs RunFfplan (planning/ffplan.h) afresh: the domain and
// problem files are read and parsed again every time, and nothing is kept
// between requests, so the answer and exit code are those of a fresh
// `ffplan ARGS`. End of file on stdin: exit 0. A failure to capture or
// write the output: a message on stderr, exit 5 (ffplan's internal error).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "nmr_deliberation/planning/ffplan.h"

namespace {

// An open_memstream stream and its buffer.
class Capture {
 public:
  Capture() : file_(open_memstream(&buffer_, &size_)) {}
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  ~Capture() {
    if (file_ != nullptr) std::fclose(file_);
    std::free(buffer_);
  }
  std::FILE* file() const { return file_; }
  // Closes the stream; the bytes stay readable.
  bool Finish() {
    const bool ok = file_ != nullptr && std::fclose(file_) == 0;
    file_ = nullptr;
    return ok;
  }
  const char* data() const { return buffer_ != nullptr ? buffer_ : ""; }
  std::size_t size() const { return size_; }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* file_ = nullptr;
};

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> words;
  if (line.empty()) return words;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    words.push_back(line.substr(start, tab - start));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  return words;
}

bool WriteAll(const char* data, std::size_t size) {
  return size == 0 || std::fwrite(data, 1, size, stdout) == size;
}

}  // namespace

int main() {
  char* line_buffer = nullptr;
  std::size_t line_capacity = 0;
  int code = 0;
  while (true) {
    const ssize_t n = getline(&line_buffer, &line_capacity, stdin);
    if (n < 0) break;  // end of file
    std::string line(line_buffer, static_cast<std::size_t>(n));
    if (!line.empty() && line.back() == '\n') line.pop_back();
    if (!line.empty() && line.back() == '\r') line.pop_back();

    std::vector<std::string> args = SplitTabs(line);
    args.insert(args.begin(), "ffplan");
    std::vector<const char*> argv;
    argv.reserve(args.size() + 1);
    for (const std::string& arg : args) argv.push_back(arg.c_str());
    argv.push_back(nullptr);

    Capture out;
    Capture err;
    if (out.file() == nullptr || err.file() == nullptr) {
      std::fprintf(stderr, "ffplan_serve: open_memstream: %s\n",
                   std::strerror(errno));
      code = nmr_deliberation::planning::kExitInternal;
      break;
    }
    const int exit_code = nmr_deliberation::planning::RunFfplan(
        static_cast<int>(args.size()), argv.data(), out.file(), err.file());
    if (!out.Finish() || !err.Finish()) {
      std::fprintf(stderr, "ffplan_serve: cannot capture ffplan's output\n");
      code = nmr_deliberation::planning::kExitInternal;
      break;
    }
    const bool newline = out.size() > 0 && out.data()[out.size() - 1] != '\n';
    const std::string sentinel =
        std::string(newline ? "\n" : "") + "ffplan-serve: end " +
        std::to_string(exit_code) + " " + std::to_string(err.size()) + "\n";
    if (!WriteAll(out.data(), out.size()) ||
        !WriteAll(sentinel.data(), sentinel.size()) ||
        !WriteAll(err.data(), err.size()) || std::fflush(stdout) != 0) {
      std::fprintf(stderr, "ffplan_serve: cannot write the response: %s\n",
                   std::strerror(errno));
      code = nmr_deliberation::planning::kExitInternal;
      break;
    }
  }
  std::free(line_buffer);
  return code;
}
