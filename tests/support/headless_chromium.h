// What the browser tests share: the flags that run Debian's chromium headless on a
// file:// page with software WebGL (no GPU, no sandbox, files may load files), and the
// undoing of the HTML escapes --dump-dom puts into attribute and text values.
#pragma once

#include <string>
#include <utility>

namespace ggtwin_test {

inline constexpr const char* kChromiumFlags =
    " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --use-angle=swiftshader"
    " --allow-file-access-from-files --virtual-time-budget=10000";

inline std::string html_unescape(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""},
                                 {"&lt;", "<"},
                                 {"&gt;", ">"},
                                 {"&amp;", "&"}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, from.size(), to);
  }
  return s;
}

}  // namespace ggtwin_test
