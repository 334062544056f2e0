#pragma once
// The Gradescope autograder as one zip that carries its own glint: the binary,
// its data, and every shared library a check loads except the C library, so
// the image's package manager (Ubuntu on Gradescope, not the Debian glint was
// built on) installs nothing. The libraries are not a list kept by hand: they
// are what the loader reports while this very glint checks its Lambert
// solution (LD_DEBUG=files, the isolated child included, so libepoxy's
// dlopen of libEGL/libGLESv2, Mesa's EGL driver and llvmpipe are seen), plus
// ldd of each of those objects.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

// One shared object the bundle carries: where it was loaded from here, and
// where it goes in the zip (glint/lib/NAME, or glint/lib/dri/NAME for Mesa's
// drivers, which Mesa finds through LIBGL_DRIVERS_PATH, not the loader).
struct BundledLibrary {
    std::filesystem::path source;
    std::string zip_path;
    std::uintmax_t size = 0;
};

struct BundleSpec {
    std::filesystem::path glint_exe;   // the ELF to carry (this process's)
    std::filesystem::path data_root;   // its cases/, shaders/, references/ go in
    std::filesystem::path meshes;      // OBJ meshes to carry, or empty
    std::filesystem::path trace_root;  // data whose shaders/lambert.* the traced check runs
    std::filesystem::path work;        // scratch for the trace (created, removed on success)
    std::string run_autograder;        // the two scripts at the zip's root
    std::string setup;
    std::string course;                // course.toml at the zip's root ("" none)
};

struct BundleSummary {
    std::vector<BundledLibrary> libraries;
    std::uintmax_t library_bytes = 0;
    std::uintmax_t data_files = 0;
    std::uintmax_t zip_bytes = 0;
};

// Whether a shared object's file name is glibc's (libc, libm, libpthread,
// libdl, librt, the loader, and glibc's smaller libraries): those must come
// from the machine, matching its loader, and are never bundled.
bool is_c_library(const std::string& file_name);

// The shared objects `exe` loads while it checks trace_root's Lambert
// solution, then their ldd closure, less the C library; exe itself excluded.
std::vector<BundledLibrary> trace_libraries(const BundleSpec& spec);

// The glibc version of this process (the one the traced libraries ran on).
std::string c_library_version();

// Writes `zip` (via libzip): setup.sh and run_autograder at the root and the
// self-contained glint/ beside them. Returns what went in.
BundleSummary write_autograder_zip(const BundleSpec& spec, const std::filesystem::path& zip);

// The launcher glint/bin/glint: sets the loader's and Mesa's search paths to
// the bundle's own and execs the ELF in glint/libexec.
std::string bundle_launcher_script();

// The EGL vendor file naming the bundled Mesa EGL driver.
std::string egl_vendor_json(const std::string& egl_mesa_file_name);

}  // namespace glint
