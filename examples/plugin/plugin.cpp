// Once per plugin library: the protean version it is built against and the function that
// registers what its other files declared with PROTEAN_REGISTER_*.
#include "controllers/plugins/plugin_registry.hpp"

PROTEAN_PLUGIN_LIBRARY()
