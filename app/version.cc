#include "app/commands.h"

namespace app {
const char* Version() { return RATCHET_VERSION_STRING; }
}  // namespace app
