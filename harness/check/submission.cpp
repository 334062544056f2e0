#include "check/submission.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include <fmt/format.h>

#include "util/error.hpp"
#include "util/printable.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    for (auto& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

// File names as a message shows them: escaped (a name is the student's bytes),
// at most ten, then how many more.
std::string names(const std::vector<fs::path>& files) {
    std::string out;
    for (size_t i = 0; i < files.size() && i < 10; ++i) out += (out.empty() ? "" : ", ") + printable(files[i].string());
    if (files.size() > 10) out += fmt::format(" and {} more", files.size() - 10);
    return out;
}

enum class Candidate { none, vertex, fragment, zip, shaderlab_json };

Candidate candidate_of(const fs::path& file) {
    const std::string ext = lower(file.extension().string());
    if (ext == ".vert") return Candidate::vertex;
    if (ext == ".frag") return Candidate::fragment;
    if (ext == ".zip") return Candidate::zip;
    if (lower(file.filename().string()) == "shaderlab.json") return Candidate::shaderlab_json;
    return Candidate::none;
}

// A zip unpacked on a Mac carries __MACOSX/ with a "._name" beside each file:
// resource forks, never the shaders.
bool skipped_name(const std::string& name) { return name.empty() || name[0] == '.' || name == "__MACOSX"; }

struct Found {
    std::vector<fs::path> verts, frags, zips, jsons;
    std::vector<fs::path> linked_candidates, linked_other;  // links, by what their names would be
    std::vector<fs::path> special;                          // candidates that are FIFOs, devices, sockets
    std::vector<fs::path> too_deep;                         // folders below kMaxSubmissionDepth
    bool too_many = false;
    std::string unreadable;
};

void walk(const fs::path& root, Found& f) {
    struct Pending {
        fs::path rel;
        int depth;
    };
    std::vector<Pending> stack{{fs::path(), 0}};
    size_t seen = 0;
    while (!stack.empty()) {
        const Pending here = stack.back();
        stack.pop_back();
        std::error_code ec;
        fs::directory_iterator it(root / here.rel, ec), end;
        for (; !ec && it != end; it.increment(ec)) {
            if (++seen > kMaxSubmissionEntries) {
                f.too_many = true;
                return;
            }
            const fs::path name = it->path().filename();
            if (skipped_name(name.string())) continue;
            const fs::path rel = here.rel / name;
            std::error_code st_ec;
            // symlink_status: the entry itself, never what a link points to.
            const fs::file_status st = it->symlink_status(st_ec);
            if (st_ec) continue;
            const Candidate c = candidate_of(name);
            if (fs::is_symlink(st)) {
                (c == Candidate::none ? f.linked_other : f.linked_candidates).push_back(rel);
            } else if (fs::is_directory(st)) {
                if (here.depth + 1 > kMaxSubmissionDepth) f.too_deep.push_back(rel);
                else stack.push_back({rel, here.depth + 1});
            } else if (c != Candidate::none && !fs::is_regular_file(st)) {
                f.special.push_back(rel);
            } else {
                switch (c) {
                    case Candidate::vertex: f.verts.push_back(rel); break;
                    case Candidate::fragment: f.frags.push_back(rel); break;
                    case Candidate::zip: f.zips.push_back(rel); break;
                    case Candidate::shaderlab_json: f.jsons.push_back(rel); break;
                    case Candidate::none: break;
                }
            }
        }
        if (ec && f.unreadable.empty())
            f.unreadable = fmt::format("cannot read {}: {}", here.rel.empty() ? "the folder" : printable(here.rel.string()),
                                       ec.message());
    }
}

}  // namespace

Submission inspect_submission(const fs::path& folder) {
    Submission s;
    s.dir = folder;
    s.name = folder.filename().string();
    Found f;
    walk(folder, f);
    for (auto* list : {&f.verts, &f.frags, &f.zips, &f.jsons, &f.linked_candidates, &f.linked_other, &f.special})
        std::sort(list->begin(), list->end());

    // What cannot be read safely decides first: grading around it could pick
    // the wrong pair, and a message must never quote what a link points to.
    if (!f.unreadable.empty()) {
        s.problem = f.unreadable;
        return s;
    }
    if (f.too_many) {
        s.problem = fmt::format("the folder holds more than {} entries; glint looks at no more (upload the shaders, "
                                "not a whole project tree)", kMaxSubmissionEntries);
        return s;
    }
    if (!f.linked_candidates.empty()) {
        s.problem = fmt::format("{} {} a symbolic link; glint reads only files uploaded in the submission and never "
                                "follows a link (upload the file itself)",
                                names(f.linked_candidates), f.linked_candidates.size() == 1 ? "is" : "are");
        return s;
    }
    if (!f.special.empty()) {
        s.problem = fmt::format("{}: not a regular file (a FIFO, socket or device); upload the file itself",
                                names(f.special));
        return s;
    }
    const std::string not_followed =
        f.linked_other.empty() && f.too_deep.empty()
            ? ""
            : fmt::format(" (not looked into:{}{})",
                          f.linked_other.empty() ? "" : fmt::format(" symbolic links {}", names(f.linked_other)),
                          f.too_deep.empty() ? ""
                                             : fmt::format(" folders deeper than {} levels {}", kMaxSubmissionDepth,
                                                           names(f.too_deep)));

    if (f.verts.size() == 1 && f.frags.size() == 1) {
        s.kind = Submission::Kind::shader_pair;
        s.vertex = f.verts[0];
        s.fragment = f.frags[0];
        return s;
    }
    if (f.jsons.size() == 1) {
        s.kind = Submission::Kind::project;
        s.project = f.jsons[0];
        return s;
    }
    if (f.jsons.empty() && f.zips.size() == 1) {
        s.kind = Submission::Kind::project;
        s.project = f.zips[0];
        return s;
    }
    if (f.jsons.size() + f.zips.size() > 1) {
        std::vector<fs::path> exports = f.jsons;
        exports.insert(exports.end(), f.zips.begin(), f.zips.end());
        s.problem = fmt::format("several ShaderLabWeb exports ({}); expected one", names(exports));
        return s;
    }
    if (f.verts.empty() && f.frags.empty()) {
        s.problem = "no shaders: expected one *.vert and one *.frag, a shaderlab.json or a ShaderLabWeb *.zip" +
                    not_followed;
        return s;
    }
    if (f.verts.size() > 1 || f.frags.size() > 1)
        s.problem = fmt::format("ambiguous shaders: {} *.vert ({}) and {} *.frag ({}); expected exactly one of each",
                                f.verts.size(), names(f.verts), f.frags.size(), names(f.frags));
    else
        s.problem = (f.verts.empty() ? fmt::format("no *.vert beside {}", names(f.frags))
                                     : fmt::format("no *.frag beside {}", names(f.verts))) +
                    not_followed;
    return s;
}

std::vector<Submission> find_submissions(const fs::path& dir) {
    std::vector<std::pair<fs::path, bool>> entries;  // path, is a link
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code st_ec;
        const fs::file_status st = it->symlink_status(st_ec);
        if (st_ec) continue;
        // A link is a row of its own: followed, it would grade another
        // student's folder (or loop) as this one; dropped, the summary would
        // count fewer submissions than there are entries.
        if (fs::is_symlink(st)) entries.emplace_back(it->path(), true);
        else if (fs::is_directory(st)) entries.emplace_back(it->path(), false);
    }
    if (ec) throw InputError(fmt::format("{}: cannot read the submissions folder: {}", dir.string(), ec.message()));
    std::sort(entries.begin(), entries.end());
    std::vector<Submission> out;
    for (const auto& [path, link] : entries) {
        if (!link) {
            out.push_back(inspect_submission(path));
            continue;
        }
        Submission s;
        s.dir = path;
        s.name = path.filename().string();
        s.problem = "a symbolic link, not a folder: glint does not follow links (a submission is a folder of the "
                    "student's own files)";
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace glint
