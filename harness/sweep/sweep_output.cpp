#include "sweep/sweep_output.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include "util/error.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string csv_field(std::string s) {
    for (char& c : s)
        if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ';';
    return s;
}

// A gnuplot double-quoted string.
std::string gp_string(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

}  // namespace

std::string slope_text(const std::optional<double>& s) {
    if (!s) return "n/a";
    return std::abs(*s) < 0.005 ? std::string("0.00") : fmt::format("{:+.2f}", *s);
}

namespace {

// Text for gnuplot's enhanced mode, its markup characters escaped.
std::string gp_plain(std::string_view s) {
    std::string out;
    for (char c : s) {
        if (c == '^' || c == '_' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}') out += "\\";
        out += c;
    }
    return out;
}

// A slope as an exponent in enhanced text: V^{-0.81}.
std::string power(std::string_view base, const std::optional<double>& slope) {
    return fmt::format("{}^{{{}}}", base, slope_text(slope));
}

// 1-based CSV columns the script reads.
constexpr int kColSeries = 1, kColValue = 3, kColVertices = 4, kColWidth = 6, kColHeight = 7, kColRmse = 8,
              kColGlMs = 12, kColCase = 14, kColStatus = 17;

}  // namespace

std::optional<SweepMetric> parse_sweep_metric(std::string_view name) {
    if (name == "rmse") return SweepMetric::rmse;
    if (name == "max") return SweepMetric::max;
    if (name == "p99") return SweepMetric::p99;
    return std::nullopt;
}

std::string_view sweep_metric_name(SweepMetric m) {
    switch (m) {
        case SweepMetric::rmse: return "rmse";
        case SweepMetric::max: return "max";
        case SweepMetric::p99: return "p99";
    }
    return "?";
}

double metric_of(const SweepRow& row, SweepMetric m) {
    switch (m) {
        case SweepMetric::rmse: return row.rmse;
        case SweepMetric::max: return row.max;
        case SweepMetric::p99: return row.p99;
    }
    return 0.0;
}

double knob_measure(const SweepRow& row) {
    switch (row.knob) {
        case Knob::tessellation: return double(row.vertices);
        case Knob::image_size: return double(row.width) * double(row.height);
        default: return row.value;
    }
}

std::string_view knob_measure_name(Knob knob) {
    switch (knob) {
        case Knob::tessellation: return "vertices";
        case Knob::image_size: return "pixels";
        case Knob::shininess: return "shininess";
        case Knob::scale: return "scale";
    }
    return "?";
}

std::optional<double> loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> lx, ly;
    for (size_t i = 0; i < x.size() && i < y.size(); ++i)
        if (x[i] > 0.0 && y[i] > 0.0 && std::isfinite(x[i]) && std::isfinite(y[i])) {
            lx.push_back(std::log(x[i]));
            ly.push_back(std::log(y[i]));
        }
    const size_t n = lx.size();
    if (n < 2) return std::nullopt;
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < n; ++i) {
        mx += lx[i];
        my += ly[i];
    }
    mx /= double(n);
    my /= double(n);
    double sxx = 0.0, sxy = 0.0;
    for (size_t i = 0; i < n; ++i) {
        sxx += (lx[i] - mx) * (lx[i] - mx);
        sxy += (lx[i] - mx) * (ly[i] - my);
    }
    if (sxx <= 1e-24) return std::nullopt;
    return sxy / sxx;
}

FitRange parse_fit_range(std::string_view spec) {
    const size_t colon = spec.find(':');
    if (colon == std::string_view::npos || spec.find(':', colon + 1) != std::string_view::npos)
        throw InputError(fmt::format("--fit {}: expected FROM:TO (knob values; either may be left out)", spec));
    const auto number = [&](std::string_view t, double fallback) {
        if (t.empty()) return fallback;
        double v = 0.0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
            throw InputError(fmt::format("--fit {}: \"{}\" is not a number", spec, t));
        return v;
    };
    FitRange r;
    r.from = number(spec.substr(0, colon), r.from);
    r.to = number(spec.substr(colon + 1), r.to);
    if (r.from > r.to) throw InputError(fmt::format("--fit {}: FROM is larger than TO", spec));
    return r;
}

std::vector<CurveSlopes> fit_slopes(const std::vector<SweepRow>& rows, const FitRange& range) {
    std::vector<CurveSlopes> out;
    for (const auto& r : rows) {
        const auto same = [&](const CurveSlopes& c) { return c.series == r.series && c.case_name == r.case_name; };
        if (std::find_if(out.begin(), out.end(), same) != out.end()) continue;
        CurveSlopes c;
        c.curve = r.curve.empty() ? r.series : r.curve;
        c.series = r.series;
        c.case_name = r.case_name;
        c.series_index = r.series_index;
        c.case_index = r.case_index;
        out.push_back(std::move(c));
    }
    for (CurveSlopes& c : out) {
        std::vector<double> measure, gl, ref, err[3];
        for (const auto& r : rows) {
            if (r.series != c.series || r.case_name != c.case_name || r.status != PointStatus::ok || !range.contains(r.value))
                continue;
            measure.push_back(knob_measure(r));
            gl.push_back(r.gl_ms);
            ref.push_back(r.reference_ms);
            for (int m = 0; m < 3; ++m) err[m].push_back(metric_of(r, SweepMetric(m)));
        }
        c.points = measure.size();
        c.gl_vs_measure = loglog_slope(measure, gl);
        c.reference_vs_measure = loglog_slope(measure, ref);
        for (int m = 0; m < 3; ++m) {
            c.vs_measure[m] = loglog_slope(measure, err[m]);
            c.vs_gl[m] = loglog_slope(gl, err[m]);
            c.vs_reference[m] = loglog_slope(ref, err[m]);
        }
    }
    return out;
}

const std::vector<std::string>& sweep_csv_columns() {
    static const std::vector<std::string> columns{
        "series", "knob",     "value",   "vertices", "triangles", "width",  "height",  "rmse_lsb", "max_lsb",
        "p99_lsb", "failing_fraction", "gl_ms", "reference_ms", "case", "task", "against", "status", "message"};
    return columns;
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
    std::string out;
    for (size_t i = 0; i < sweep_csv_columns().size(); ++i) out += (i ? "," : "") + sweep_csv_columns()[i];
    out += "\n";
    for (const auto& r : rows) {
        const bool ok = r.status == PointStatus::ok;
        const auto num = [&](double v) { return ok ? fmt::format("{:.6g}", v) : std::string(); };
        out += fmt::format("{},{},{:g},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.series), knob_name(r.knob),
                           r.value, r.vertices, r.triangles, r.width, r.height, num(r.rmse), num(r.max), num(r.p99),
                           num(r.failing_fraction), num(r.gl_ms), num(r.reference_ms), csv_field(r.case_name),
                           task_info(r.task).name, task_info(r.against).name, point_status_name(r.status),
                           csv_field(r.message));
    }
    return out;
}

std::string gnuplot_script(const std::vector<SweepRow>& rows, const PlotOptions& o) {
    const std::vector<CurveSlopes> slopes = fit_slopes(rows, o.fit);
    const int metric_col = kColRmse + int(o.metric);
    std::string measure_expr, measure_label, measure_format = "%g", symbol;
    switch (o.knob) {
        case Knob::tessellation:
            measure_expr = fmt::format("${}", kColVertices);
            measure_label = "mesh vertices V";
            measure_format = "10^{%T}";
            symbol = "V";
            break;
        case Knob::image_size:
            measure_expr = fmt::format("(${}*${})", kColWidth, kColHeight);
            measure_label = "image pixels N (width x height)";
            measure_format = "10^{%T}";
            symbol = "N";
            break;
        case Knob::shininess:
            measure_expr = fmt::format("${}", kColValue);
            measure_label = "shininess s (specular exponent)";
            symbol = "s";
            break;
        case Knob::scale:
            measure_expr = fmt::format("${}", kColValue);
            measure_label = "model scale k (uniform)";
            symbol = "k";
            break;
    }
    const std::string metric_label = o.metric == SweepMetric::rmse  ? "RMSE"
                                     : o.metric == SweepMetric::max ? "max error"
                                                                    : "99th-percentile error";
    // Layout in pixels: title, two panels side by side, their x labels, then
    // the key (one line per curve) across the figure.
    const int width = 1200, title_h = 64, panel_h = 540, xlabel_h = 100, row_h = 29;
    const int key_h = row_h * int(slopes.size() + 1) + 24;
    const int height = title_h + panel_h + xlabel_h + key_h;
    const auto screen_y = [&](int px_from_bottom) { return double(px_from_bottom) / double(height); };

    // Okabe-Ito colours, one per series; point and dash types tell the cases apart.
    static const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#999999"};
    static const int kPoints[] = {7, 5, 9, 13, 11};
    static const int kDashes[] = {1, 2, 4, 5, 3};

    std::string s;
    s += fmt::format("# Written by glint sweep. Regenerate the PNG in this directory with: gnuplot {}.gp\n",
                     o.png_name.substr(0, o.png_name.rfind('.')));
    s += fmt::format("csv = {}\n", gp_string(o.csv_name));
    s += fmt::format("if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {{\n"
                     "    set terminal pngcairo size {0},{1} enhanced font \"Sans,17\" linewidth 1.5\n"
                     "}} else {{\n"
                     "    set terminal png size {0},{1} enhanced\n"
                     "}}\n", width, height);
    s += fmt::format("set output {}\n", gp_string(o.png_name));
    s += "set encoding utf8\n"
         "set datafile separator \",\"\n"
         "set logscale xy\n"
         "set format y \"%g\"\n"
         "set grid xtics ytics mxtics mytics lc rgb \"#e4e4e4\"\n"
         "set tics nomirror out\n"
         "set style data linespoints\n";
    for (size_t i = 0; i < slopes.size(); ++i)
        s += fmt::format("set linetype {} lc rgb \"{}\" lw 2 pt {} ps 1.4 dt {}\n", i + 1,
                         kColours[slopes[i].series_index % std::size(kColours)], kPoints[slopes[i].case_index % std::size(kPoints)],
                         kDashes[slopes[i].case_index % std::size(kDashes)]);
    s += fmt::format("set ylabel \"{} against the truth [LSB = 1/255]\" offset 0.5,0\n", metric_label);
    s += fmt::format("set multiplot title {} noenhanced font \",18\"\n", gp_string(o.title));
    s += fmt::format("set tmargin at screen {:.4f}\nset bmargin at screen {:.4f}\n", screen_y(height - title_h),
                     screen_y(key_h + xlabel_h));
    s += "set lmargin at screen 0.105\nset rmargin at screen 0.49\nunset key\n";
    s += fmt::format("set format x \"{}\"\n", measure_format);
    s += fmt::format("set xlabel \"{}\"\n", measure_label);
    const auto plot = [&](const std::string& x_expr, bool with_key) {
        std::string cmd = "plot \\\n";
        for (size_t i = 0; i < slopes.size(); ++i) {
            const CurveSlopes& c = slopes[i];
            const std::string sel = fmt::format("(strcol({}) eq {} && strcol({}) eq {} && strcol({}) eq \"ok\" ? ", kColSeries,
                                                gp_string(c.series), kColCase, gp_string(c.case_name), kColStatus);
            const std::string x = sel + x_expr + " : NaN)";
            const std::string y = sel + fmt::format("${}", metric_col) + " : NaN)";
            const std::string title =
                fmt::format("{}:   {} ∝ {}, {};   t ∝ {}", gp_plain(c.curve), sweep_metric_name(o.metric),
                            power(symbol, c.vs_measure[int(o.metric)]), power("t", c.vs_gl[int(o.metric)]),
                            power(symbol, c.gl_vs_measure));
            cmd += fmt::format("    csv every ::1 using {}:{} lt {} {}, \\\n", x, y, i + 1,
                               with_key ? "title " + gp_string(title) : "notitle");
            // Each point labelled with the knob's value, alternately above and below the curve.
            cmd += fmt::format("    csv every ::1 using {}:{}:(sprintf(\"%g\", ${})) with labels offset char 0.7,{} "
                               "font \",13\" tc rgb \"{}\" notitle{}\n",
                               x, y, kColValue, i % 2 ? "-0.8" : "0.8", kColours[c.series_index % std::size(kColours)],
                               i + 1 < slopes.size() ? ", \\" : "");
        }
        return cmd;
    };
    s += plot(measure_expr, false);
    s += "set lmargin at screen 0.585\nset rmargin at screen 0.975\n";
    s += "set format x \"%g\"\n";
    s += fmt::format("set xlabel \"GL render + readback t [ms, median of {}]\"\n", o.repeat);
    s += "set ylabel \"\"\n";
    const std::string fitted =
        o.fit.from > 0.0 || std::isfinite(o.fit.to)
            ? fmt::format(" over {} {}..{}", knob_name(o.knob), o.fit.from > 0.0 ? fmt::format("{:g}", o.fit.from) : "",
                          std::isfinite(o.fit.to) ? fmt::format("{:g}", o.fit.to) : "")
            : std::string();
    s += fmt::format("set key at screen 0.04,{:.4f} left top vertical maxcols 1 Left reverse samplen 3 spacing 1.1 "
                     "nobox font \",17\" title {} noenhanced\n",
                     screen_y(key_h - 8),
                     gp_string(fmt::format("least-squares fits on log-log axes{}", fitted)));
    s += plot(fmt::format("${}", kColGlMs), true);
    s += "unset multiplot\n";
    return s;
}

std::string run_gnuplot(const fs::path& script) {
    const fs::path dir = script.has_parent_path() ? script.parent_path() : fs::path(".");
    const std::string name = script.filename().string();
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = ::fork();
    if (pid < 0) return "fork() failed";
    if (pid == 0) {
        if (::chdir(dir.c_str()) != 0) ::_exit(126);
        ::execlp("gnuplot", "gnuplot", name.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return "gnuplot not found (Debian: apt-get install gnuplot-nox)";
    if (WIFEXITED(status)) return fmt::format("gnuplot exited with status {}", WEXITSTATUS(status));
    return fmt::format("gnuplot was killed by signal {}", WTERMSIG(status));
}

}  // namespace glint
