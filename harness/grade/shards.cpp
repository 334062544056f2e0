#include "grade/shards.hpp"

#include <charconv>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "report/class_index.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/json_dump.hpp"
#include "util/printable.hpp"

namespace glint {

namespace fs = std::filesystem;
using nlohmann::json;

ShardSpec parse_shard_spec(std::string_view text) {
    const auto bad = [&](const std::string& why) {
        return InputError(fmt::format("--shard {}: {} (K/N: shard K of N, 1 <= K <= N, e.g. 1/4)", printable(text), why));
    };
    const size_t slash = text.find('/');
    if (slash == std::string_view::npos) throw bad("no '/'");
    ShardSpec s;
    const auto number = [&](std::string_view part, size_t& v) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
        if (part.empty() || ec != std::errc() || end != part.data() + part.size()) throw bad("not two whole numbers");
    };
    number(text.substr(0, slash), s.index);
    number(text.substr(slash + 1), s.count);
    if (s.count < 1 || s.count > 10000) throw bad("N must be 1 to 10000");
    if (s.index < 1) throw bad("shards are counted from 1");
    if (s.index > s.count) throw bad("K is larger than N");
    return s;
}

std::vector<Submission> shard_of(const std::vector<Submission>& all, ShardSpec shard) {
    std::vector<Submission> out;
    for (size_t i = 0; i < all.size(); ++i)
        if (i % shard.count == shard.index - 1) out.push_back(all[i]);
    return out;
}

void apply_course(std::vector<GradeResult>& results, const CourseFile& course, std::string_view task) {
    for (auto& r : results) {
        r.max_points = round_points(course.total(task));
        std::vector<CaseForScore> cases;
        for (const auto& [name, verdict] : r.cases)
            cases.push_back({name, verdict == "pass"  ? CaseForScore::Kind::passed
                                   : verdict == "n/a" ? CaseForScore::Kind::not_applicable
                                                      : CaseForScore::Kind::failed});
        // Only a check whose cases ran earns points (a rejected pair reports none).
        const bool ran = r.verdict == GradeVerdict::pass || r.verdict == GradeVerdict::fail ||
                         r.verdict == GradeVerdict::timed_out || r.verdict == GradeVerdict::crashed;
        r.points = ran && !cases.empty() ? round_points(score_cases(course, task, cases).earned) : 0.0;
    }
}

namespace {

std::string hex(std::string_view s) {
    std::string out;
    for (unsigned char ch : s) out += fmt::format("{:02x}", unsigned(ch));
    return out;
}

std::optional<std::string> unhex(const std::string& s) {
    if (s.size() % 2) return std::nullopt;
    std::string out;
    for (size_t i = 0; i < s.size(); i += 2) {
        unsigned v = 0;
        const auto [end, ec] = std::from_chars(s.data() + i, s.data() + i + 2, v, 16);
        if (ec != std::errc() || end != s.data() + i + 2) return std::nullopt;
        out += char(v);
    }
    return out;
}

json result_json(const GradeResult& r) {
    json cases = json::array();
    for (const auto& [name, verdict] : r.cases) cases.push_back({name, verdict});
    json j = {{"folder", hex(r.folder)},
              {"submission", r.submission},
              {"verdict", grade_verdict_name(r.verdict)},
              {"cases_passed", r.cases_passed},
              {"cases_total", r.cases_total},
              {"score", r.score},
              {"diagnosis", r.diagnosis},
              {"wall_s", r.wall_s},
              {"cases", cases}};
    if (r.max_points) {
        j["points"] = *r.points;
        j["max_points"] = *r.max_points;
    }
    if (r.cross_check) j["cross_check"] = *r.cross_check;
    return j;
}

}  // namespace

std::string course_digest(std::string_view text) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
    return fmt::format("{:016x}", h);
}

std::string class_record_json(const ClassRecord& rec) {
    json listing = json::array();
    for (const auto& f : rec.listing) listing.push_back(hex(f));
    json results = json::array();
    for (const auto& r : rec.results) results.push_back(result_json(r));
    json j = {{"glint_grade", 1},
              {"task", rec.task},
              {"shard", rec.shard ? json{{"index", rec.shard->index}, {"count", rec.shard->count}} : json()},
              {"course", rec.course},
              {"listing", listing},
              {"results", results}};
    return dump_json(j, 1) + "\n";
}

ClassRecord read_class_record(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: no such file: not the output of glint grade", file.string()));
    std::ostringstream text;
    text << in.rdbuf();
    const json j = json::parse(text.str(), nullptr, false);
    const auto bad = [&](const std::string& why) {
        return InputError(fmt::format("{}: not a grade.json glint wrote: {}", file.string(), why));
    };
    if (!j.is_object() || j.value("glint_grade", 0) != 1) throw bad("no \"glint_grade\": 1");
    try {
        ClassRecord rec;
        rec.task = j.at("task").get<std::string>();
        rec.course = j.at("course").get<std::string>();
        if (j.at("shard").is_object()) rec.shard = ShardSpec{j["shard"].at("index").get<size_t>(), j["shard"].at("count").get<size_t>()};
        for (const auto& f : j.at("listing")) {
            const auto raw = unhex(f.get<std::string>());
            if (!raw) throw bad("a listing entry is not hex");
            rec.listing.push_back(*raw);
        }
        for (const auto& e : j.at("results")) {
            GradeResult r;
            const auto folder = unhex(e.at("folder").get<std::string>());
            const auto verdict = parse_grade_verdict(e.at("verdict").get<std::string>());
            if (!folder || !verdict) throw bad("a result without a folder or with an unknown verdict");
            r.folder = *folder;
            r.submission = e.at("submission").get<std::string>();
            r.verdict = *verdict;
            r.cases_passed = e.at("cases_passed").get<size_t>();
            r.cases_total = e.at("cases_total").get<size_t>();
            r.score = e.at("score").get<double>();
            r.diagnosis = e.at("diagnosis").get<std::string>();
            r.wall_s = e.at("wall_s").get<double>();
            for (const auto& c : e.at("cases")) r.cases.emplace_back(c.at(0).get<std::string>(), c.at(1).get<std::string>());
            if (e.contains("max_points")) {
                r.points = e.at("points").get<double>();
                r.max_points = e.at("max_points").get<double>();
            }
            if (e.contains("cross_check")) r.cross_check = e.at("cross_check").get<std::string>();
            rec.results.push_back(std::move(r));
        }
        return rec;
    } catch (const json::exception& e) {
        throw bad(e.what());
    }
}

void write_class_files(const fs::path& out, const ClassRecord& rec) {
    write_file_atomically(out / "summary.csv", summary_csv(rec.results));
    write_file_atomically(out / "grade.json", class_record_json(rec));
    std::vector<ClassRow> rows;
    for (const auto& r : rec.results) {
        ClassRow row;
        row.name = r.submission;
        std::error_code ec;
        if (fs::is_regular_file(out / r.folder / "report" / "index.html", ec)) row.href = url_path({r.folder, "report", "index.html"});
        else if (fs::is_regular_file(out / r.folder / "output.txt", ec)) row.href = url_path({r.folder, "output.txt"});
        row.verdict = std::string(grade_verdict_name(r.verdict));
        row.cases_passed = r.cases_passed;
        row.cases_total = r.cases_total;
        row.score = r.score;
        if (r.max_points) row.points = std::make_pair(*r.points, *r.max_points);
        row.diagnosis = r.diagnosis;
        for (const auto& [name, verdict] : r.cases)
            if (verdict != "pass" && verdict != "n/a") row.failed_cases.push_back(name);
        rows.push_back(std::move(row));
    }
    write_file_atomically(out / "index.html", class_index_html(rec.task, rows));
}

ClassRecord merge_shards(const std::vector<fs::path>& shards, const fs::path& out) {
    if (shards.empty()) throw InputError("--merge: no shard output folders given");
    const auto normal = [](const fs::path& p) { return fs::weakly_canonical(fs::absolute(p)).lexically_normal(); };
    const fs::path o = normal(out);
    std::vector<ClassRecord> recs;
    for (const auto& s : shards) {
        const fs::path d = normal(s);
        const auto [d_end, o_it] = std::mismatch(d.begin(), d.end(), o.begin(), o.end());
        if (d_end == d.end())
            throw InputError(fmt::format("--out {}: must not be a shard's folder or lie inside one ({})", o.string(), d.string()));
        recs.push_back(read_class_record(s / "grade.json"));
        if (!recs.back().shard)
            throw InputError(fmt::format("{}: not a shard (graded without --shard)", s.string()));
    }
    const ClassRecord& first = recs.front();
    const size_t n = first.shard->count;
    std::map<size_t, size_t> by_index;
    for (size_t i = 0; i < recs.size(); ++i) {
        const ClassRecord& r = recs[i];
        const auto name = [&] { return shards[i].string(); };
        if (r.shard->count != n)
            throw InputError(fmt::format("{}: shard {}/{}, but {} is of {}", name(), r.shard->index, r.shard->count,
                                         shards[0].string(), n));
        if (r.task != first.task)
            throw InputError(fmt::format("{}: graded --task {}, {} --task {}", name(), r.task, shards[0].string(), first.task));
        if (r.course != first.course)
            throw InputError(fmt::format("{}: graded with another course file (--config) than {}", name(), shards[0].string()));
        if (r.listing != first.listing)
            throw InputError(fmt::format("{}: saw other submissions than {}: the shards must grade the same folder",
                                         name(), shards[0].string()));
        if (!by_index.emplace(r.shard->index, i).second)
            throw InputError(fmt::format("{}: shard {}/{} given twice", name(), r.shard->index, n));
    }
    for (size_t k = 1; k <= n; ++k)
        if (!by_index.count(k)) throw InputError(fmt::format("--merge: shard {}/{} is missing", k, n));

    ClassRecord merged;
    merged.task = first.task;
    merged.course = first.course;
    merged.listing = first.listing;
    std::map<std::string, std::pair<const GradeResult*, size_t>> found;
    for (size_t i = 0; i < recs.size(); ++i)
        for (const auto& r : recs[i].results) found.emplace(r.folder, std::make_pair(&r, i));
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) throw InputError(fmt::format("--out {}: cannot create it: {}", out.string(), ec.message()));
    for (size_t i = 0; i < merged.listing.size(); ++i) {
        const std::string& folder = merged.listing[i];
        const size_t k = i % n + 1;
        const auto it = found.find(folder);
        if (it == found.end() || recs[it->second.second].shard->index != k)
            throw InputError(fmt::format("{}: submission {} was not graded (shard {} was interrupted?)",
                                         shards[by_index[k]].string(), printable(folder), k));
        merged.results.push_back(*it->second.first);
        const fs::path from = shards[it->second.second] / folder, to = out / folder;
        fs::remove_all(to, ec);
        // The shard wrote these folders itself; copy_symlinks keeps anything odd a link, never followed.
        fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    }
    write_class_files(out, merged);
    return merged;
}

}  // namespace glint
