#pragma once
// DIR/index.html: one self-contained page (inline CSS, no script, nothing from
// the network) with the overall verdict and diagnosis at the top, the shader
// diagnostics when a pair was rejected, and per case — failing cases first —
// the student's image, the reference and the error map side by side with the
// numbers. The images are the PNGs beside it (DIR/<case>/result.png,
// reference.png, error.png), written by the isolated child as cases finish,
// embedded in the page as data: URIs (only where the file is there and the
// case rendered), so index.html alone is the whole report.
#include <filesystem>
#include <string>

#include "outcome/run_report.hpp"

namespace glint {

// The page for `report`, embedding the images found under `dir`.
std::string html_report(const RunReport& report, const std::filesystem::path& dir);

// Writes DIR/index.html atomically.
void write_html_report(const std::filesystem::path& dir, const RunReport& report);

}  // namespace glint
