#include "check/submission.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    for (auto& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

std::string names(const std::vector<fs::path>& files) {
    std::string out;
    for (const auto& f : files) out += (out.empty() ? "" : ", ") + f.string();
    return out;
}

}  // namespace

Submission inspect_submission(const fs::path& folder) {
    Submission s;
    s.dir = folder;
    s.name = folder.filename().string();
    std::vector<fs::path> verts, frags, zips;
    bool shaderlab_json = false;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        if (!entry.is_regular_file(ec)) continue;
        const fs::path file = entry.path().filename();
        const std::string ext = lower(file.extension().string());
        if (ext == ".vert") verts.push_back(file);
        else if (ext == ".frag") frags.push_back(file);
        else if (ext == ".zip") zips.push_back(file);
        else if (lower(file.string()) == "shaderlab.json") {
            shaderlab_json = true;
            s.project = file;
        }
    }
    if (ec) {
        s.problem = fmt::format("cannot read the folder: {}", ec.message());
        return s;
    }
    std::sort(verts.begin(), verts.end());
    std::sort(frags.begin(), frags.end());
    std::sort(zips.begin(), zips.end());
    if (verts.size() == 1 && frags.size() == 1) {
        s.kind = Submission::Kind::shader_pair;
        s.vertex = verts[0];
        s.fragment = frags[0];
        return s;
    }
    if (shaderlab_json) {
        s.kind = Submission::Kind::project;
        return s;
    }
    if (zips.size() == 1) {
        s.kind = Submission::Kind::project;
        s.project = zips[0];
        return s;
    }
    if (zips.size() > 1) {
        s.problem = fmt::format("several ShaderLabWeb exports ({}); expected one", names(zips));
        return s;
    }
    if (verts.empty() && frags.empty()) {
        s.problem = "no shaders: expected one *.vert and one *.frag, a shaderlab.json or a ShaderLabWeb *.zip";
        return s;
    }
    if (verts.size() > 1 || frags.size() > 1)
        s.problem = fmt::format("ambiguous shaders: {} *.vert ({}) and {} *.frag ({}); expected exactly one of each",
                                verts.size(), names(verts), frags.size(), names(frags));
    else
        s.problem = verts.empty() ? fmt::format("no *.vert beside {}", names(frags))
                                  : fmt::format("no *.frag beside {}", names(verts));
    return s;
}

std::vector<Submission> find_submissions(const fs::path& dir) {
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code ec;
        if (entry.is_directory(ec)) folders.push_back(entry.path());
    }
    std::sort(folders.begin(), folders.end());
    std::vector<Submission> out;
    for (const auto& f : folders) out.push_back(inspect_submission(f));
    return out;
}

}  // namespace glint
