// `ggtwin plugins --params NAME`: the parameters a plugin reads, as a table for the
// terminal, a JSON array or a Markdown section (docs/parameters.md is made of these).
#pragma once

#include <ostream>

#include "ggtwin/plugin_params.h"

namespace ggtwin::cli {

enum class ParamsFormat { table, json, markdown };

void print_plugin_params(const PluginParams& plugin, ParamsFormat format, std::ostream& out);

}  // namespace ggtwin::cli
