#pragma once
// The commit the program was built from (git describe at build time; "unknown" when the
// source is not a git clone), for `protean --version`.

namespace protean::tools {

const char* build_commit();

}  // namespace protean::tools
