#pragma once
// Small helpers shared by the unit tests: vector comparison and a scratch directory.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include <glm/vec3.hpp>

#include "mesh/procedural.hpp"
#include "scene/scene.hpp"

namespace glint::test {

// A UV sphere under a point light, lit with the task's material (Lambert reads
// only the object colour), seen from `camera`: the reference tests' scene.
inline Scene lit_sphere(Task task, int segments, int rings, int width, int height, const glm::dvec3& camera) {
    Scene s;
    s.task = task;
    s.mesh = std::make_shared<Mesh>(make_sphere(segments, rings));
    s.width = width;
    s.height = height;
    s.camera.position = camera;
    s.light.type = LightType::point;
    s.light.position = {2.0, 3.0, 4.0};
    s.material.object_color = {0.9, 0.6, 0.3};
    if (task != Task::lambert) {
        s.light.color = glm::dvec3(1.0, 0.9, 0.8);
        s.material.ka = 0.1;
        s.material.kd = 0.7;
        s.material.ks = 0.5;
        s.material.shininess = 20.0;
    }
    return s;
}

inline ::testing::AssertionResult near3(const glm::dvec3& actual, const glm::dvec3& expected, double eps = 1e-12) {
    for (int i = 0; i < 3; ++i) {
        if (!(std::abs(actual[i] - expected[i]) <= eps))
            return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ", " << actual.z
                                                 << ") != expected (" << expected.x << ", " << expected.y << ", "
                                                 << expected.z << ") at component " << i;
    }
    return ::testing::AssertionSuccess();
}

// A fresh directory under the system temp dir, removed with everything in it.
class ScratchDir {
public:
    ScratchDir() {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string tag = info ? std::string(info->test_suite_name()) + "." + info->name() : "glint";
        path_ = std::filesystem::temp_directory_path() /
                ("glint-unit-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + tag);
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    // Writes `contents` to path()/name (creating subdirectories) and returns the full path.
    std::filesystem::path write(const std::string& name, const std::string& contents) const {
        const auto p = path_ / name;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << contents;
        return p;
    }

private:
    std::filesystem::path path_;
};

}  // namespace glint::test
