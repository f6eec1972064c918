#include "ggtwin/error.h"

namespace ggtwin {

// Out-of-line destructors give each exception type one typeinfo, shared by plugins.
InputError::~InputError() = default;
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;

}  // namespace ggtwin
