#pragma once
#include <filesystem>

#include "outcome/run_report.hpp"

namespace glint {

// DIR/<case>/result.png (what the student's shader shows), reference.png (the
// CPU reference, quantised as the canvas would) and error.png (the error map).
// Written by whoever holds the images: the isolated child, right after the case.
void write_case_images(const std::filesystem::path& dir, const CaseOutcome& c);

// DIR/report.json and DIR/summary.txt (the images are already there).
void write_report_dir(const std::filesystem::path& dir, const RunReport& report);

// The error map: passing pixels as dim grey context (partial ones tinted
// blue), failing ones from red to yellow with the size of the error, NaN/Inf magenta.
Rgba8Image error_map_image(const CaseOutcome& c);
Rgba8Image quantised(const DoubleImage& reference);

}  // namespace glint
