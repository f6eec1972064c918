// key=value command-line arguments of the stand-in nodes.
#pragma once

#include <cstdlib>
#include <map>
#include <string>

namespace ggtwin::test {

class Args {
 public:
  Args(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto eq = a.find('=');
      if (eq != std::string::npos) values_[a.substr(0, eq)] = a.substr(eq + 1);
    }
  }
  [[nodiscard]] std::string str(const std::string& key, const std::string& fallback) const {
    auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }
  [[nodiscard]] double num(const std::string& key, double fallback) const {
    auto it = values_.find(key);
    return it == values_.end() ? fallback : std::atof(it->second.c_str());
  }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace ggtwin::test
