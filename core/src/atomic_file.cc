#include "ggtwin/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>

namespace ggtwin {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  // pid + a process-wide counter: unique across processes and across threads.
  static std::atomic<unsigned long> counter{0};
  const std::filesystem::path tmp = path.string() + ".tmp." +
                                    std::to_string(static_cast<long>(::getpid())) + "." +
                                    std::to_string(counter.fetch_add(1));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
      write(out);
      out.close();  // flushes: a full disk shows here, not in a destructor that cannot say so
      if (!out) throw std::runtime_error(path.string() + ": write failed (disk full?)");
    }
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw std::runtime_error(from.string() + ": cannot open for reading");
  if (to.has_parent_path()) std::filesystem::create_directories(to.parent_path());
  // An empty source would set the stream's failbit: nothing to copy then.
  const bool empty = std::filesystem::file_size(from) == 0;
  write_file_atomically(to, [&](std::ostream& out) {
    if (!empty) out << in.rdbuf();
  });
}

}  // namespace ggtwin
