#include "app/io/version.h"

namespace app {
const char* Version() { return RATCHET_VERSION_STRING; }
}  // namespace app
