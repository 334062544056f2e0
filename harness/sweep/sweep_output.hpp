#pragma once
// What a sweep writes: the CSV, the fitted log-log slopes, and a gnuplot
// script next to the CSV that draws error against run time (and against the
// knob's own measure: vertices, pixels, the value itself), which glint runs.
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/sweep.hpp"

namespace glint {

enum class SweepMetric { rmse, max, p99 };
std::optional<SweepMetric> parse_sweep_metric(std::string_view name);  // "rmse", "max", "p99"
std::string_view sweep_metric_name(SweepMetric m);
double metric_of(const SweepRow& row, SweepMetric m);

// The x a knob's error falls along: vertices for tessellation, pixels
// (width x height) for the image size, the value itself otherwise.
double knob_measure(const SweepRow& row);
std::string_view knob_measure_name(Knob knob);  // "vertices", "pixels", "shininess", "scale"

// Least-squares slope of log(y) against log(x) over the points where both are
// positive; nullopt with fewer than two distinct x.
std::optional<double> loglog_slope(const std::vector<double>& x, const std::vector<double>& y);
std::string slope_text(const std::optional<double>& s);  // "-1.02", "+0.31", "0.00", "n/a"

// The knob values whose points enter the fits (inclusive); all by default.
struct FitRange {
    double from = 0.0;
    double to = std::numeric_limits<double>::infinity();
    bool contains(double v) const { return v >= from && v <= to; }
};
// "FROM:TO" (either side may be empty). Throws InputError.
FitRange parse_fit_range(std::string_view spec);

struct CurveSlopes {
    std::string curve;      // the rows' curve label
    std::string series, case_name;
    size_t series_index = 0, case_index = 0;
    size_t points = 0;      // ok points in the fit range
    std::optional<double> vs_measure[3], vs_gl[3], vs_reference[3];  // error's slopes, indexed by SweepMetric
    std::optional<double> gl_vs_measure, reference_vs_measure;        // the run times' slopes against the knob's measure
};
// One entry per curve (case and series) in the order the rows have them;
// only ok points within `range` are fitted.
std::vector<CurveSlopes> fit_slopes(const std::vector<SweepRow>& rows, const FitRange& range = {});

// The CSV's header, in column order.
const std::vector<std::string>& sweep_csv_columns();
std::string sweep_csv(const std::vector<SweepRow>& rows);

struct PlotOptions {
    std::string csv_name;   // the CSV as the script reads it: a name in the script's own directory
    std::string png_name;   // likewise, the image it writes
    std::string title;
    SweepMetric metric = SweepMetric::rmse;
    Knob knob = Knob::tessellation;
    int repeat = 5;
    FitRange fit;
};
std::string gnuplot_script(const std::vector<SweepRow>& rows, const PlotOptions& o);

// Runs `gnuplot SCRIPT` in the script's directory. Returns an empty string on
// success, else what went wrong (gnuplot missing, its exit status).
std::string run_gnuplot(const std::filesystem::path& script);

}  // namespace glint
