#include "sweep/sweep_output.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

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

std::string slope_text(const std::optional<double>& s) { return s ? fmt::format("{:+.2f}", *s) : std::string("n/a"); }

// 1-based CSV columns the script reads.
constexpr int kColSeries = 1, kColValue = 3, kColVertices = 4, kColWidth = 6, kColHeight = 7, kColRmse = 8,
              kColGlMs = 12, kColStatus = 17;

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

std::vector<CurveSlopes> fit_slopes(const std::vector<SweepRow>& rows) {
    std::vector<std::string> order;
    for (const auto& r : rows)
        if (std::find(order.begin(), order.end(), r.series) == order.end()) order.push_back(r.series);
    std::vector<CurveSlopes> out;
    for (const std::string& series : order) {
        CurveSlopes c;
        c.series = series;
        std::vector<double> measure, gl, ref, err[3];
        for (const auto& r : rows) {
            if (r.series != series || r.status != PointStatus::ok) continue;
            measure.push_back(knob_measure(r));
            gl.push_back(r.gl_ms);
            ref.push_back(r.reference_ms);
            for (int m = 0; m < 3; ++m) err[m].push_back(metric_of(r, SweepMetric(m)));
        }
        c.points = measure.size();
        for (int m = 0; m < 3; ++m) {
            c.vs_measure[m] = loglog_slope(measure, err[m]);
            c.vs_gl[m] = loglog_slope(gl, err[m]);
            c.vs_reference[m] = loglog_slope(ref, err[m]);
        }
        out.push_back(std::move(c));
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
    const std::vector<CurveSlopes> slopes = fit_slopes(rows);
    const int metric_col = kColRmse + int(o.metric);
    const std::string_view measure = knob_measure_name(o.knob);
    std::string measure_expr, measure_label;
    switch (o.knob) {
        case Knob::tessellation:
            measure_expr = fmt::format("${}", kColVertices);
            measure_label = "mesh vertices";
            break;
        case Knob::image_size:
            measure_expr = fmt::format("(${}*${})", kColWidth, kColHeight);
            measure_label = "image pixels (width x height)";
            break;
        case Knob::shininess:
            measure_expr = fmt::format("${}", kColValue);
            measure_label = "shininess (specular exponent)";
            break;
        case Knob::scale:
            measure_expr = fmt::format("${}", kColValue);
            measure_label = "model scale (uniform)";
            break;
    }
    const std::string metric_label = o.metric == SweepMetric::rmse  ? "RMSE"
                                     : o.metric == SweepMetric::max ? "max error"
                                                                    : "99th-percentile error";
    std::string s;
    s += "# Written by glint sweep. Regenerate the PNG in this directory with: gnuplot " + o.png_name.substr(0, o.png_name.rfind('.')) +
         ".gp\n";
    s += fmt::format("csv = {}\n", gp_string(o.csv_name));
    s += "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
         "    set terminal pngcairo size 1280,860 font \"Sans,16\" linewidth 1.5\n"
         "} else {\n"
         "    set terminal png size 1280,860\n"
         "}\n";
    s += fmt::format("set output {}\n", gp_string(o.png_name));
    s += "set encoding utf8\n"
         "set datafile separator \",\"\n"
         "set logscale xy\n"
         "set format x \"%g\"\n"
         "set format y \"%g\"\n"
         "set grid xtics ytics mxtics mytics lc rgb \"#e0e0e0\"\n"
         "set border lw 1\n"
         "set tics nomirror\n"
         "set style data linespoints\n";
    s += fmt::format("set ylabel \"{} against the truth [LSB = 1/255]\"\n", metric_label);
    s += fmt::format("set multiplot title {} noenhanced\n", gp_string(o.title));
    // Two panels side by side above a key that spans the figure.
    const double key_top = 0.06 + 0.045 * double((slopes.size() + 1) / 2);
    s += fmt::format("set lmargin at screen 0.08\nset rmargin at screen 0.49\nset tmargin at screen 0.91\n"
                     "set bmargin at screen {:.3f}\n", key_top + 0.09);
    s += "unset key\n";
    s += fmt::format("set xlabel \"{}\"\n", measure_label);
    const auto plot = [&](const std::string& x_expr, bool with_key) {
        std::string cmd = "plot \\\n";
        for (size_t i = 0; i < slopes.size(); ++i) {
            const CurveSlopes& c = slopes[i];
            const std::string sel = fmt::format("(strcol({}) eq {} && strcol({}) eq \"ok\" ? ", kColSeries,
                                                gp_string(c.series), kColStatus);
            const std::string x = sel + x_expr + " : NaN)";
            const std::string y = sel + fmt::format("${}", metric_col) + " : NaN)";
            const std::string title =
                with_key ? fmt::format("{}: slope {} vs {}, {} vs GL time", c.series,
                                       slope_text(c.vs_measure[int(o.metric)]), measure, slope_text(c.vs_gl[int(o.metric)]))
                         : std::string();
            cmd += fmt::format("    csv every ::1 using {}:{} lt {} pt {} lw 2 ps 1.5 {}, \\\n", x, y, i + 1, 5 + 2 * (i % 4),
                               with_key ? "title " + gp_string(title) + " noenhanced" : "notitle");
            cmd += fmt::format("    csv every ::1 using {}:{}:(sprintf(\"%g\", ${})) with labels offset char 0.9,0.7 "
                               "font \",12\" tc lt {} notitle{}\n",
                               x, y, kColValue, i + 1, i + 1 < slopes.size() ? ", \\" : "");
        }
        return cmd;
    };
    s += plot(measure_expr, false);
    s += fmt::format("set lmargin at screen 0.57\nset rmargin at screen 0.98\n");
    s += fmt::format("set xlabel \"GL render + readback [ms, median of {}]\"\n", o.repeat);
    s += "set ylabel \"\"\n";
    s += fmt::format("set key at screen 0.5,{:.3f} center top horizontal maxcols 2 samplen 2 spacing 1.2 "
                     "box lc rgb \"#bbbbbb\" font \",14\"\n", key_top);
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
