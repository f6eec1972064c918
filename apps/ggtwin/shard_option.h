// The command line's `--shard I/N` (1 <= I <= N), shared by run and datagen.
#pragma once

#include <sstream>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/protocol.h"

namespace ggtwin::cli {

inline RunShard parse_shard_option(const std::string& text) {
  RunShard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 ||
      s.index < 1 || s.index > s.count)
    throw InputError("--shard: '" + text + "' is not I/N with 1 <= I <= N");
  return s;
}

}  // namespace ggtwin::cli
