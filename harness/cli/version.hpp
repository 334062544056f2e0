#pragma once
// glint --version: the version, what it was built with (glslang from its
// headers, the EGL/Mesa packages from pkg-config and dpkg at configure time),
// what the EGL/GL driver reports now, and where the bundled data is found.
#include <string>

namespace glint {

std::string version_text();

}  // namespace glint
