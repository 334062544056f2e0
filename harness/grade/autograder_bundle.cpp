#include "grade/autograder_bundle.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <fmt/format.h>
#include <gnu/libc-version.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zip.h>

#include "util/error.hpp"

extern char** environ;

namespace glint {

namespace fs = std::filesystem;

namespace {

// Runs argv with extra environment entries, stdin from /dev/null, stdout and
// stderr into `log`; returns the exit status (128+signal if killed).
int run_logged(const std::vector<std::string>& argv_s, const std::vector<std::string>& extra_env, const fs::path& log) {
    std::vector<std::string> env_s;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e;
        const bool overridden = std::any_of(extra_env.begin(), extra_env.end(), [&](const std::string& x) {
            return entry.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
        });
        if (!overridden) env_s.push_back(entry);
    }
    env_s.insert(env_s.end(), extra_env.begin(), extra_env.end());
    std::vector<char*> argv, envp;
    std::vector<std::string> args = argv_s;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto& e : env_s) envp.push_back(e.data());
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string out = log.string();
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw InputError(fmt::format("cannot start {}: {}", argv_s[0], std::strerror(rc)));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return WEXITSTATUS(status);
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Mesa's drivers are opened by path from LIBGL_DRIVERS_PATH, so they keep
// their folder; everything else is found by soname through LD_LIBRARY_PATH.
std::string zip_path_for(const fs::path& loaded) {
    const std::string name = loaded.filename().string();
    if (loaded.parent_path().filename() == "dri") return "glint/lib/dri/" + name;
    return "glint/lib/" + name;
}

}  // namespace

bool is_c_library(const std::string& name) {
    static const std::regex glibc(
        R"(^(ld-linux[-a-z0-9_.]*\.so\.[0-9]+|ld64\.so\.[0-9]+|libc\.so\.6|libm\.so\.6|libmvec\.so\.1|libpthread\.so\.0|)"
        R"(libdl\.so\.2|librt\.so\.1|libresolv\.so\.2|libutil\.so\.1|libanl\.so\.1|libnsl\.so\.1|libnss_[a-z0-9_]+\.so\.2|)"
        R"(libBrokenLocale\.so\.1|libthread_db\.so\.1|libc_malloc_debug\.so\.0|libmemusage\.so|libpcprofile\.so)$)");
    return std::regex_match(name, glibc);
}

std::string c_library_version() { return gnu_get_libc_version(); }

std::vector<BundledLibrary> trace_libraries(const BundleSpec& spec) {
    const fs::path vert = spec.trace_root / "shaders" / "lambert.vert";
    const fs::path frag = spec.trace_root / "shaders" / "lambert.frag";
    if (!fs::is_regular_file(vert) || !fs::is_regular_file(frag))
        throw InputError(fmt::format("{}: no shaders/lambert.vert and .frag to trace what a check loads",
                                     spec.trace_root.string()));
    fs::remove_all(spec.work);
    fs::create_directories(spec.work);
    const fs::path log = spec.work / "check.log";
    std::vector<std::string> argv{spec.glint_exe.string(), "check", "--task", "lambert", vert.string(), frag.string(),
                                  "--root", spec.trace_root.string(), "--timeout", "120"};
    if (!spec.meshes.empty()) argv.insert(argv.end(), {"--meshes", spec.meshes.string()});
    // LD_DEBUG_OUTPUT writes one file per process: the parent's and, from the
    // fork, the isolated child's, where the GL stack is actually loaded.
    const int rc = run_logged(argv, {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + (spec.work / "ld").string()}, log);
    if (rc != 0)
        throw InputError(fmt::format("the traced `glint check` of {} exited {} (expected 0, PASS); it printed:\n{}",
                                     vert.string(), rc, read_text(log)));

    // "calling init: PATH" is the loader naming each object as it runs it,
    // dlopen'ed ones included.
    std::vector<fs::path> traced;
    std::set<std::string> seen;
    const std::regex init(R"(calling init: (/\S+))");
    for (const auto& entry : fs::directory_iterator(spec.work)) {
        if (entry.path().filename().string().rfind("ld.", 0) != 0) continue;
        std::ifstream in(entry.path());
        std::string line;
        std::smatch m;
        while (std::getline(in, line))
            if (std::regex_search(line, m, init) && seen.insert(m[1]).second) traced.emplace_back(m[1].str());
    }
    const bool saw_driver = std::any_of(traced.begin(), traced.end(), [](const fs::path& p) {
        return p.parent_path().filename() == "dri";
    });
    if (!saw_driver)
        throw InputError(fmt::format("the loader trace of `glint check` shows no Mesa DRI driver (llvmpipe): "
                                     "the GL work did not run where it was traced; log:\n{}", read_text(log)));

    // ldd adds what an object needs but the traced run happened not to
    // initialise (an object without constructors says no "calling init").
    std::vector<fs::path> all = traced;
    const std::regex arrow(R"(^\s*(\S+) => (/\S+) \(0x)");
    std::vector<fs::path> queue = traced;
    queue.push_back(spec.glint_exe);
    for (std::size_t i = 0; i < queue.size(); ++i) {
        const fs::path ldd_log = spec.work / "ldd.txt";
        const int lrc = run_logged({"ldd", queue[i].string()}, {}, ldd_log);
        if (lrc != 0) throw InputError(fmt::format("ldd {} exited {}:\n{}", queue[i].string(), lrc, read_text(ldd_log)));
        std::istringstream lines(read_text(ldd_log));
        std::string line;
        std::smatch m;
        while (std::getline(lines, line)) {
            if (!std::regex_search(line, m, arrow)) continue;
            const fs::path dir = fs::path(m[2].str()).parent_path();
            // Named as the dependant asks for it (the soname), found where ldd found it.
            const fs::path p = dir / m[1].str();
            if (seen.insert(p.string()).second) {
                all.push_back(p);
                queue.push_back(p);
            }
        }
    }

    std::vector<BundledLibrary> libs;
    std::map<std::string, fs::path> by_zip_path;
    for (const auto& p : all) {
        if (p == spec.glint_exe || fs::equivalent(p, spec.glint_exe)) continue;
        if (is_c_library(p.filename().string())) continue;
        const std::string zp = zip_path_for(p);
        const auto [it, inserted] = by_zip_path.emplace(zp, p);
        if (!inserted) {
            if (!fs::equivalent(it->second, p))
                throw InputError(fmt::format("two different libraries would be {} in the bundle: {} and {}", zp,
                                             it->second.string(), p.string()));
            continue;
        }
        libs.push_back({p, zp, fs::file_size(p)});  // file_size follows the soname link
    }
    std::sort(libs.begin(), libs.end(), [](const auto& a, const auto& b) { return a.zip_path < b.zip_path; });
    return libs;
}

std::string bundle_launcher_script() {
    return R"sh(#!/bin/sh
# glint from this bundle, whatever the machine has installed: the loader finds
# every library in ../lib (LD_LIBRARY_PATH replaces, not extends, so nothing of
# the image's is preferred), libglvnd's libEGL loads the Mesa EGL driver that
# ../share/glvnd names, and Mesa opens llvmpipe from ../lib/dri. Only the C
# library comes from the machine. Shell builtins only: no tool the image may lack.
case "$0" in */*) here=${0%/*} ;; *) here=. ;; esac
here=$(cd "$here/.." && pwd -P) || exit 127
export LD_LIBRARY_PATH="$here/lib"
export LIBGL_DRIVERS_PATH="$here/lib/dri"
export __EGL_VENDOR_LIBRARY_FILENAMES="$here/share/glvnd/egl_vendor.d/50_mesa.json"
unset __EGL_VENDOR_LIBRARY_DIRS LD_PRELOAD
export GLINT_ROOT="${GLINT_ROOT:-$here/share/glint}"
if [ -z "${GLINT_MESHES:-}" ] && [ -d "$here/share/glint/meshes" ]; then
  export GLINT_MESHES="$here/share/glint/meshes"
fi
exec "$here/libexec/glint" "$@"
)sh";
}

std::string egl_vendor_json(const std::string& egl_mesa_file_name) {
    // A bare file name: libglvnd dlopens it, and dlopen searches the
    // launcher's LD_LIBRARY_PATH, wherever the bundle was unpacked.
    return fmt::format("{{\n    \"file_format_version\" : \"1.0.0\",\n    \"ICD\" : {{\n        \"library_path\" : \"{}\"\n    }}\n}}\n",
                       egl_mesa_file_name);
}

namespace {

class ZipWriter {
public:
    explicit ZipWriter(const fs::path& path) : path_(path) {
        int err = 0;
        zip_ = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
        if (!zip_) {
            zip_error_t e;
            zip_error_init_with_code(&e, err);
            const std::string msg = zip_error_strerror(&e);
            zip_error_fini(&e);
            throw OutputError(fmt::format("{}: cannot create: {}", path.string(), msg));
        }
    }
    ~ZipWriter() {
        if (zip_) zip_discard(zip_);
    }
    ZipWriter(const ZipWriter&) = delete;
    ZipWriter& operator=(const ZipWriter&) = delete;

    void add_file(const std::string& name, const fs::path& source, bool executable) {
        zip_source_t* s = zip_source_file(zip_, source.c_str(), 0, -1);  // -1: to the end
        if (!s) fail(name);
        add(name, s, executable);
    }
    void add_text(const std::string& name, std::string text, bool executable) {
        texts_.push_back(std::move(text));  // libzip reads it at close
        zip_source_t* s = zip_source_buffer(zip_, texts_.back().data(), texts_.back().size(), 0);
        if (!s) fail(name);
        add(name, s, executable);
    }
    void close() {
        if (zip_close(zip_) != 0) fail("(writing)");
        zip_ = nullptr;
    }

private:
    void add(const std::string& name, zip_source_t* s, bool executable) {
        const zip_int64_t idx = zip_file_add(zip_, name.c_str(), s, ZIP_FL_ENC_UTF_8);
        if (idx < 0) {
            zip_source_free(s);
            fail(name);
        }
        // Unix mode in the high half: unzip restores the executable bits
        // (setup.sh sets them again in case an unpacker ignores them).
        const zip_uint32_t mode = executable ? 0100755 : 0100644;
        zip_file_set_external_attributes(zip_, static_cast<zip_uint64_t>(idx), 0, ZIP_OPSYS_UNIX, mode << 16);
    }
    [[noreturn]] void fail(const std::string& name) {
        throw OutputError(fmt::format("{}: {}: {}", path_.string(), name, zip_strerror(zip_)));
    }

    fs::path path_;
    zip_t* zip_ = nullptr;
    std::deque<std::string> texts_;
};

// Every regular file below `from` (links are followed only as the data's own
// layout; a course's root is the instructor's, not a student's).
std::uintmax_t add_tree(ZipWriter& z, const fs::path& from, const std::string& to) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(from, fs::directory_options::follow_directory_symlink))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) z.add_file(to + "/" + fs::relative(f, from).generic_string(), f, false);
    return files.size();
}

}  // namespace

BundleSummary write_autograder_zip(const BundleSpec& spec, const fs::path& zip) {
    BundleSummary summary;
    summary.libraries = trace_libraries(spec);
    const auto egl_mesa = std::find_if(summary.libraries.begin(), summary.libraries.end(), [](const auto& l) {
        return l.source.filename().string().rfind("libEGL_mesa.so", 0) == 0;
    });
    if (egl_mesa == summary.libraries.end())
        throw InputError("the loader trace of `glint check` shows no libEGL_mesa (Mesa's EGL driver for libglvnd)");

    const fs::path tmp = zip.string() + ".part";
    {
        ZipWriter z(tmp);
        z.add_text("setup.sh", spec.setup, true);
        z.add_text("run_autograder", spec.run_autograder, true);
        if (!spec.course.empty()) z.add_text("course.toml", spec.course, false);
        z.add_text("glint/bin/glint", bundle_launcher_script(), true);
        z.add_file("glint/libexec/glint", spec.glint_exe, true);
        z.add_text("glint/share/glvnd/egl_vendor.d/50_mesa.json", egl_vendor_json(egl_mesa->source.filename().string()),
                   false);
        for (auto& lib : summary.libraries) {
            z.add_file(lib.zip_path, lib.source, false);
            summary.library_bytes += lib.size;
        }
        for (const char* dir : {"cases", "shaders", "references"})
            if (fs::is_directory(spec.data_root / dir))
                summary.data_files += add_tree(z, spec.data_root / dir, std::string("glint/share/glint/") + dir);
        if (!spec.meshes.empty()) summary.data_files += add_tree(z, spec.meshes, "glint/share/glint/meshes");
        z.close();
    }
    fs::rename(tmp, zip);
    summary.zip_bytes = fs::file_size(zip);
    fs::remove_all(spec.work);
    return summary;
}

}  // namespace glint
