#include "report/image_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "compare/shown_image.hpp"
#include "outcome/outcome_json.hpp"
#include "report/html_report.hpp"
#include "report/text_report.hpp"
#include "util/atomic_file.hpp"
#include "util/png_io.hpp"

namespace glint {

Rgba8Image quantised(const DoubleImage& reference) {
    Rgba8Image out(reference.width, reference.height);
    for (size_t i = 0; i < reference.size(); ++i) {
        const auto& p = reference.pixels[i];
        out.pixels[i] = {to_unorm8(p.r), to_unorm8(p.g), to_unorm8(p.b), 255};
    }
    return out;
}

Rgba8Image error_map_image(const CaseOutcome& c) {
    Rgba8Image out(c.error_map.width, c.error_map.height);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            const double e = c.error_map.at(x, y);
            const Rgba8& s = c.shown.at(x, y);
            Rgba8& o = out.at(x, y);
            if (std::isnan(e)) {
                o = {255, 0, 255, 255};
            } else if (e > c.tolerance.lsb) {
                // log scale: just over tolerance is red, 64 LSB and more is yellow
                const double t = std::clamp(std::log2(e / std::max(c.tolerance.lsb, 1e-3)) / 6.0, 0.0, 1.0);
                o = {255, uint8_t(std::lround(255 * t)), 0, 255};
            } else {
                const auto grey = uint8_t((int(s.r) + int(s.g) + int(s.b)) / 12);
                const bool partial = c.coverage.width && c.coverage.at(x, y) == Coverage::partial;
                o = {grey, grey, uint8_t(partial ? std::min(255, grey + 60) : grey), 255};
            }
        }
    }
    return out;
}

void write_case_images(const std::filesystem::path& dir, const CaseOutcome& c) {
    if (!c.shown.width) return;
    const auto base = dir / c.name;
    write_png(base / "result.png", c.shown);
    write_png(base / "reference.png", quantised(c.reference));
    write_png(base / "error.png", error_map_image(c));
}

void write_report_dir(const std::filesystem::path& dir, const RunReport& report) {
    write_file_atomically(dir / "report.json", dump_json(to_json(report), 2) + "\n");
    std::ostringstream text;
    write_text_report(text, report, false, true);  // the report directory keeps every figure
    write_file_atomically(dir / "summary.txt", text.str());
    write_html_report(dir, report);
}

}  // namespace glint
