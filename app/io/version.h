// The program version, written into every output that records provenance (scene.resolved.yaml,
// summary.yaml, material files, exports).
#pragma once

namespace app {

const char* Version();

}  // namespace app
