// Compiled only into librdfl.so (cmake/rdflSharedLibrary.cmake), which otherwise has
// no sources of its own: the plugin API version the shared engine was built with, so
// that tools can ask an installed librdfl.so which plugins it accepts.
#include "core/plugin_api.h"

extern "C" __attribute__((visibility("default"))) int rdfl_library_plugin_api_version() {
  return RDFL_PLUGIN_API_VERSION;
}
