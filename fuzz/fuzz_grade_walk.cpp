// libFuzzer: submission discovery (glint grade's folder walker, and the
// autograder's `check --submission`) over a directory tree the input builds in
// a temporary folder: folders, files named like shaders and exports, FIFOs,
// hidden and __MACOSX entries, names with control bytes, and symbolic links to
// a secret file and folder outside the tree, to other entries, to ".", "..",
// themselves and nowhere.
//
// Checked beyond "no crash": every top-level folder and link has exactly one
// row; a runnable submission's files are regular files reached without any
// link below its folder, and reading them never yields the secret; reading any
// link in the tree is refused; no problem message holds a raw control byte.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "check/submission.hpp"
#include "check/submission_files.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace glint;

namespace {

constexpr const char* kSecret = "SECRET-BYTES-FROM-OUTSIDE";

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "finding: %s\n", what.c_str());
    std::abort();
}

void require_printable(const std::string& s, bool newlines = false) {
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (newlines && (c == '\n' || c == '\t')) continue;
        if (c < 0x20 || c == 0x7F) finding("a raw control byte in a message: " + s);
    }
}

struct Places {
    fs::path base, tree, secret_dir, secret_file;
};

const Places& places() {
    static const Places p = [] {
        const char* shm = "/dev/shm";
        std::string t = (fs::is_directory(shm) ? fs::path(shm) : fs::temp_directory_path()).string() +
                        "/glint-fuzz-walk-XXXXXX";
        if (!::mkdtemp(t.data())) std::abort();
        Places q{t, fs::path(t) / "submissions", fs::path(t) / "secret", fs::path(t) / "secret" / "shadow.frag"};
        fs::create_directories(q.secret_dir);
        std::ofstream(q.secret_file) << kSecret << "\n";
        std::ofstream(q.secret_dir / "other.vert") << kSecret << "\n";
        std::atexit([] { std::error_code ec; fs::remove_all(places().base, ec); });
        return q;
    }();
    return p;
}

class Reader {
public:
    Reader(const uint8_t* d, size_t n) : d_(d), n_(n) {}
    bool more() const { return i_ < n_; }
    uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }

private:
    const uint8_t* d_;
    size_t n_, i_ = 0;
};

std::string name_from(Reader& r) {
    static const char* const kStems[] = {"alice", "bob", "hw3", "phong", "lab", "__MACOSX", ".git", "._phong",
                                         "a b", "x\x1b[2J", "-rf", "shaderlab", "\xc3\xa9", "\x9b", "s", "t"};
    static const char* const kExts[] = {".vert", ".frag", ".zip", ".json", ".txt", "", ".VERT", ".Frag"};
    const uint8_t b = r.byte();
    std::string n = kStems[b % 16];
    n += kExts[(b >> 4) % 8];
    if (b >= 0xF0) n = "shaderlab.json";
    return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const Places& p = places();
    std::error_code ec;
    fs::remove_all(p.tree, ec);
    fs::create_directories(p.tree);
    Reader r(data, size);
    std::vector<fs::path> dirs{p.tree};   // folders made so far
    std::vector<fs::path> made;           // every entry made
    std::vector<fs::path> links;
    fs::path here = p.tree;
    for (int step = 0; step < 64 && r.more(); ++step) {
        const uint8_t op = r.byte() % 8;
        const fs::path at = here / name_from(r);
        switch (op) {
            case 0: case 1:
                if (fs::create_directory(at, ec)) {
                    dirs.push_back(at);
                    made.push_back(at);
                    if (op == 1) here = at;
                }
                break;
            case 2: case 3: {
                // Never open what is already there: a FIFO made earlier blocks the open
                // for ever (libFuzzer's timeout), and a link would write through.
                if (fs::exists(fs::symlink_status(at, ec))) break;
                std::ofstream f(at, std::ios::binary);
                const uint8_t content = r.byte();
                if (content & 1) f << "#version 300 es\nvoid main() {}\n";
                if (content & 2) f << "\x1b[31m\x01";
                made.push_back(at);
                break;
            }
            case 4: case 5: {
                fs::path target;
                const uint8_t t = r.byte();
                switch (t % 8) {
                    case 0: target = p.secret_file; break;
                    case 1: target = p.secret_dir; break;
                    case 2: target = "."; break;
                    case 3: target = ".."; break;
                    case 4: target = at.filename(); break;  // itself: a loop
                    case 5: target = "nowhere/at/all"; break;
                    case 6: target = made.empty() ? p.secret_file : made[(t / 8) % made.size()]; break;
                    default: target = fs::relative(p.secret_file, here, ec); break;
                }
                fs::create_symlink(target, at, ec);
                if (!ec) {
                    links.push_back(at);
                    made.push_back(at);
                }
                break;
            }
            case 6:
                if (::mkfifo(at.c_str(), 0600) == 0) made.push_back(at);
                break;
            default:
                here = dirs[r.byte() % dirs.size()];
                break;
        }
    }

    size_t expected_rows = 0;
    for (const auto& e : fs::directory_iterator(p.tree)) {
        const std::string n = e.path().filename().string();
        if (n.empty() || n[0] == '.') continue;
        const auto st = e.symlink_status();
        if (fs::is_symlink(st) || fs::is_directory(st)) ++expected_rows;
    }
    const std::vector<Submission> subs = find_submissions(p.tree);
    if (subs.size() != expected_rows)
        finding("rows: " + std::to_string(subs.size()) + " for " + std::to_string(expected_rows) + " entries");

    for (const Submission& s : subs) {
        require_printable(s.problem);
        std::vector<fs::path> files;
        if (s.kind == Submission::Kind::shader_pair) files = {s.vertex, s.fragment};
        if (s.kind == Submission::Kind::project) files = {s.project};
        for (const fs::path& f : files) {
            if (f.is_absolute()) finding("an absolute path found: " + f.string());
            fs::path walk = s.dir;
            for (const auto& part : f) {
                if (part == "..") finding("a path leaving the submission: " + f.string());
                walk /= part;
                if (fs::is_symlink(fs::symlink_status(walk))) finding("a path through a link: " + walk.string());
            }
            if (!fs::is_regular_file(fs::symlink_status(walk))) finding("not a regular file: " + walk.string());
        }
        if (s.kind == Submission::Kind::shader_pair) {
            try {
                const ShaderPair pair = read_check_shaders(s.dir.string(), (s.dir / s.vertex).string(),
                                                           (s.dir / s.fragment).string());
                for (const auto* text : {&pair.vertex.text, &pair.fragment.text})
                    if (text->find(kSecret) != std::string::npos) finding("the secret was read through " + s.name);
            } catch (const InputError& e) {
                const std::string what = e.what();
                require_printable(what, true);
                if (what.find(kSecret) != std::string::npos) finding("the secret in a message");
            }
        }
    }
    // Any link below a submission folder, read as a submission's file, is refused.
    for (const fs::path& link : links) {
        const fs::path rel = link.lexically_relative(p.tree);
        auto it = rel.begin();
        if (it == rel.end()) continue;
        const fs::path top = p.tree / *it;
        const fs::path below = rel.lexically_relative(*it);
        if (below.empty() || below == ".") continue;
        if (fs::is_symlink(fs::symlink_status(top))) continue;  // the folder itself is a link: a row, never read
        try {
            const ShaderFile f = read_submission_shader(top, below, below.string());
            finding("a link was read: " + link.string() + " -> " + f.text.substr(0, 40));
        } catch (const InputError&) {
        }
    }
    return 0;
}
